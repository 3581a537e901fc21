// Outputs reserved before the work: checked at once, never the same file as an input, no
// temporary left behind whatever happens, temporaries of dead processes cleared.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/runtime/atomic_file.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace noc;

namespace {

std::size_t hidden_files(const fs::path& dir) {
    std::size_t n = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        n += e.path().filename().string()[0] == '.';
    return n;
}

} // namespace

TEST_CASE("an output is checked when it is reserved", "[runtime][output]") {
    fs::path d = test::scratch_dir("pending-checks");
    // A missing folder, a folder as target, a file as the folder: refused at once.
    CHECK_THROWS_WITH(PendingOutput((d / "none" / "x.bin").string()),
                      Catch::Contains("does not exist"));
    fs::create_directories(d / "dir");
    CHECK_THROWS_WITH(PendingOutput((d / "dir").string()), Catch::Contains("is a folder"));
    std::ofstream(d / "file") << "x";
    CHECK_THROWS_WITH(PendingOutput((d / "file" / "x.bin").string()),
                      Catch::Contains("is not a folder"));
    // The same file as an input (also through another path to it).
    std::ofstream(d / "input.ttf") << "font";
    CHECK_THROWS_WITH(PendingOutput((d / "input.ttf").string(), {(d / "input.ttf").string()}),
                      Catch::Contains("also an input"));
    fs::create_symlink(d / "input.ttf", d / "link.ttf");
    CHECK_THROWS_WITH(PendingOutput((d / "link.ttf").string(), {(d / "input.ttf").string()}),
                      Catch::Contains("also an input"));
    CHECK(test::file_contents(d / "input.ttf") == "font");
    // create_folders makes the folder.
    PendingOutput made((d / "new" / "x.bin").string(), {}, true);
    CHECK(fs::is_directory(d / "new"));
}

TEST_CASE("a reserved output holds a temporary until it commits or is dropped",
          "[runtime][output]") {
    fs::path d = test::scratch_dir("pending-lifecycle");
    std::ofstream(d / "old.bin") << "previous";
    {
        PendingOutput out((d / "old.bin").string());
        CHECK(fs::exists(out.temporary()));
        CHECK(fs::path(out.temporary()).parent_path() == d);
        CHECK(hidden_files(d) == 2); // the temporary and the output's lock file
        // Dropped without a commit (the work failed): the old file stays, the temporary goes.
    }
    CHECK(hidden_files(d) == 0);
    CHECK(test::file_contents(d / "old.bin") == "previous");
    {
        PendingOutput out((d / "old.bin").string());
        CHECK_THROWS(out.commit_with([](const std::string&) { throw Error(ErrorKind::Io, "x"); }));
    }
    CHECK(hidden_files(d) == 0);
    CHECK(test::file_contents(d / "old.bin") == "previous");
    PendingOutput out((d / "old.bin").string());
    out.commit("new", 3);
    CHECK(out.committed());
    CHECK(test::file_contents(d / "old.bin") == "new");
    CHECK(hidden_files(d) == 0);
    CHECK_THROWS(out.commit("again", 5)); // once only
}

TEST_CASE("an output is reserved by one writer at a time", "[runtime][output]") {
    fs::path d = test::scratch_dir("pending-one-writer");
    const std::string target = (d / "same.nocpack").string();
    {
        PendingOutput first(target);
        // In this process: the command names one path for two outputs.
        CHECK_THROWS_WITH(PendingOutput(target), Catch::Contains("two outputs of this command"));
        // Another path to the same folder entry is the same output.
        CHECK_THROWS_WITH(PendingOutput((d / "." / "same.nocpack").string()),
                          Catch::Contains("two outputs"));
        PendingOutput other((d / "other.nocpack").string()); // a different output is free
    }
    // Released with its owner: the next writer gets it, and no lock file is left.
    PendingOutput again(target);
    again.commit("x", 1);
    CHECK(hidden_files(d) == 0);
}

TEST_CASE("check_output_folder makes and probes a folder", "[runtime][output]") {
    fs::path d = test::scratch_dir("pending-folder");
    check_output_folder((d / "a" / "b").string());
    CHECK(fs::is_directory(d / "a" / "b"));
    CHECK(hidden_files(d / "a" / "b") == 0); // the probe is gone
    std::ofstream(d / "f") << "x";
    CHECK(test::error_kind_of([&] { check_output_folder((d / "f").string()); }) == ErrorKind::Io);
    CHECK_THROWS(check_output_folder((d / "missing").string(), false));
}

// Atomic output: the bytes land exactly, a failure names the path, leaves no temporary behind
// and leaves an existing target as it was.
#include "support/test_helpers.hpp"

#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace noc;
namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_plain(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

// Every name in `dir`, so a leftover temporary shows.
std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

void write_string(const fs::path& p, const std::string& s) {
    write_file_atomically(p.string(), s.data(), s.size());
}

// Expects `f` to throw noc::Error of `kind` whose message names `path`.
template <typename F> void require_error(F&& f, ErrorKind kind, const std::string& path) {
    try {
        f();
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK(e.kind() == kind);
        INFO(e.what());
        CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
}

} // namespace

TEST_CASE("write_file_atomically writes exactly the bytes", "[runtime][atomic_file]") {
    fs::path dir = test::scratch_dir("atomic-exact");
    fs::path target = dir / "out.bin";
    // NUL, CR/LF and high bytes: nothing may be translated or cut at a zero.
    const std::string bytes("ab\0c\r\n\xff\x80z", 9);
    write_string(target, bytes);
    CHECK(fs::file_size(target) == bytes.size());
    CHECK(read_all(target) == bytes);
    CHECK(names_in(dir) == std::vector<std::string>{"out.bin"});

    write_string(dir / "empty.bin", "");
    CHECK(fs::exists(dir / "empty.bin"));
    CHECK(fs::file_size(dir / "empty.bin") == 0);
}

TEST_CASE("write_file_atomically replaces an existing file", "[runtime][atomic_file]") {
    fs::path dir = test::scratch_dir("atomic-replace");
    fs::path target = dir / "data.txt";
    write_plain(target, "an old and rather longer content");
    write_string(target, "new");
    CHECK(read_all(target) == "new"); // no tail of the old file
    write_string(target, "newer still");
    CHECK(read_all(target) == "newer still");
    CHECK(names_in(dir) == std::vector<std::string>{"data.txt"});
}

TEST_CASE("a failed atomic write names the path and leaves things as they were",
          "[runtime][atomic_file]") {
    fs::path dir = test::scratch_dir("atomic-fail");

    SECTION("a missing directory") {
        fs::path target = dir / "missing" / "sub" / "out.bin";
        require_error([&] { write_string(target, "x"); }, ErrorKind::Io, target.string());
        CHECK(names_in(dir).empty());
        CHECK_FALSE(fs::exists(dir / "missing"));
    }
    SECTION("a parent that is a file") {
        // Fails for root too, unlike a read-only directory.
        fs::path file = dir / "plain.txt";
        write_plain(file, "keep me");
        fs::path target = file / "out.bin";
        require_error([&] { write_string(target, "x"); }, ErrorKind::Io, target.string());
        CHECK(read_all(file) == "keep me");
        CHECK(names_in(dir) == std::vector<std::string>{"plain.txt"});
    }
    SECTION("a target that is a directory") {
        // The temporary is written, but cannot be renamed onto a directory: it must go.
        fs::path target = dir / "taken";
        fs::create_directories(target);
        write_plain(target / "inside.txt", "still here");
        require_error([&] { write_string(target, "x"); }, ErrorKind::Io, target.string());
        CHECK(fs::is_directory(target));
        CHECK(read_all(target / "inside.txt") == "still here");
        CHECK(names_in(dir) == std::vector<std::string>{"taken"});
        CHECK(names_in(target) == std::vector<std::string>{"inside.txt"});
    }
}

TEST_CASE("temporary_path_beside is hidden, beside the target, with its extension",
          "[runtime][atomic_file]") {
    fs::path target = fs::path("some") / "dir" / "glyphs.v2.nocpack";
    fs::path a = temporary_path_beside(target.string());
    fs::path b = temporary_path_beside(target.string());
    CHECK(a != b);
    for (const fs::path& t : {a, b}) {
        INFO(t.string());
        CHECK(t.parent_path() == target.parent_path());
        CHECK(t.extension() == ".nocpack"); // image writers choose the format by it
        std::string name = t.filename().string();
        CHECK(name.rfind(".glyphs.v2", 0) == 0);
        CHECK(name != target.filename().string());
    }
    // No directory: the temporary lies in the current one.
    fs::path bare = temporary_path_beside("frame.png");
    CHECK(bare.parent_path().empty());
    CHECK(bare.extension() == ".png");
    CHECK(bare.filename().string()[0] == '.');
}

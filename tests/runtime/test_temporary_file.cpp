// Temporaries and output locks (runtime/temporary_file, runtime/output_lock): created exclusively
// and never through a symlink, one writer per output across processes, and a sweep that removes
// only this machine's dead temporaries of noc's own form.
#include "support/test_helpers.hpp"

#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/output_lock.hpp"
#include "noc/runtime/temporary_file.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace noc;

namespace {

int entries(const fs::path& dir) {
    int n = 0;
    for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it)
        ++n;
    return n;
}

// A file whose modification time lies a minute back (the sweep leaves younger ones alone).
void plant_old(const fs::path& p, const std::string& text) {
    std::ofstream(p) << text;
    fs::last_write_time(p, fs::file_time_type::clock::now() - std::chrono::minutes(1));
}

// `name` with its "<boot>-<pid>-<n>" part's pid replaced: another process's temporary.
std::string with_pid(const std::string& name, const std::string& pid) {
    const std::size_t mark = name.rfind(".noctmp");
    const std::size_t dot = name.rfind('.', mark - 1);
    const std::size_t first = name.find('-', dot);
    const std::size_t second = name.find('-', first + 1);
    return name.substr(0, first + 1) + pid + name.substr(second);
}

} // namespace

TEST_CASE("temporary names carry this boot, the pid and a counter, and keep the extension",
          "[runtime][temporary]") {
    const fs::path a = temporary_path_beside("dir/glyphs.v2.nocpack");
    const fs::path b = temporary_path_beside("dir/glyphs.v2.nocpack");
    CHECK(a != b);
    CHECK(a.parent_path() == "dir");
    CHECK(a.extension() == ".nocpack");
    const std::string name = a.filename().string();
    CHECK(name.rfind(".glyphs.v2.", 0) == 0);
    CHECK(name.find("-" + std::to_string(::getpid()) + "-") != std::string::npos);
    CHECK(name.find(".noctmp.nocpack") != std::string::npos);
    CHECK(fs::path(temporary_path_beside("frame.png")).parent_path().empty());
}

TEST_CASE("a temporary is created exclusively and moved only while its name is its own",
          "[runtime][temporary]") {
    fs::path d = test::scratch_dir("temporary-own");
    std::ofstream(d / "victim.txt") << "keep me";
    const std::string target = (d / "out.bin").string();
    SECTION("moved into place") {
        TemporaryFile t(target);
        CHECK(fs::is_regular_file(t.path()));
        REQUIRE(::write(t.fd(), "abc", 3) == 3);
        t.move_onto(target, ErrorKind::Io);
        CHECK(test::file_contents(target) == "abc");
        CHECK(entries(d) == 2);
    }
    SECTION("its name replaced by a symlink while written: refused, nothing written through it") {
        TemporaryFile t(target);
        fs::remove(t.path());
        fs::create_symlink(d / "victim.txt", t.path());
        CHECK_THROWS_WITH(t.move_onto(target, ErrorKind::Io), Catch::Contains("replaced"));
        CHECK_FALSE(fs::exists(target));
        CHECK(test::file_contents(d / "victim.txt") == "keep me");
    }
    SECTION("dropped: removed") {
        { TemporaryFile t(target); }
        CHECK(entries(d) == 1);
    }
    SECTION("a scratch file has no name at all") {
        const int fd = open_scratch_file_beside(target, "scratch");
        REQUIRE(fd >= 0);
        CHECK(::write(fd, "x", 1) == 1);
        CHECK(entries(d) == 1);
        ::close(fd);
    }
}

TEST_CASE("a symlink at an output's lock file is never followed", "[runtime][temporary]") {
    fs::path d = test::scratch_dir("temporary-lock-link");
    std::ofstream(d / "victim.txt") << "keep me";
    const std::string target = (d / "out.nocpack").string();
    fs::create_symlink(d / "victim.txt", OutputLock::path_for(target));
    CHECK_THROWS_WITH(PendingOutput(target), Catch::Contains("lock file"));
    CHECK(test::file_contents(d / "victim.txt") == "keep me");
    CHECK_FALSE(fs::exists(target));
}

TEST_CASE("an output locked by another process is refused until that process ends",
          "[runtime][temporary]") {
    fs::path d = test::scratch_dir("temporary-lock-process");
    const std::string target = (d / "same.nocpack").string();
    int ready[2], go[2];
    REQUIRE(::pipe(ready) == 0);
    REQUIRE(::pipe(go) == 0);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        // The other writer: holds the output until told to go (no Catch2 here).
        int status = 1;
        try {
            OutputLock lock(target);
            char c = 1;
            if (::write(ready[1], &c, 1) == 1 && ::read(go[0], &c, 1) == 1) status = 0;
        } catch (...) {
        }
        ::_exit(status);
    }
    char c = 0;
    REQUIRE(::read(ready[0], &c, 1) == 1);
    CHECK_THROWS_WITH(PendingOutput(target), Catch::Contains("another noc process"));
    CHECK_FALSE(fs::exists(target));
    REQUIRE(::write(go[1], &c, 1) == 1);
    int status = -1;
    REQUIRE(::waitpid(child, &status, 0) == child);
    CHECK(status == 0);
    for (int fd : {ready[0], ready[1], go[0], go[1]})
        ::close(fd);
    PendingOutput now(target);
    now.commit("ok", 2);
    CHECK(test::file_contents(target) == "ok");
}

TEST_CASE("the sweep removes only this machine's dead temporaries of noc's own form",
          "[runtime][temporary]") {
    fs::path d = test::scratch_dir("temporary-sweep");
    if (detail::on_network_file_system(d.string())) {
        WARN("the scratch folder is on a network file system, which the sweep leaves alone");
        return;
    }
    const std::string own =
        fs::path(temporary_path_beside((d / "pack.nocpack").string())).filename().string();
    // Left by a killed bake of this boot: nobody holds its lock.
    const std::string dead = with_pid(own, "999999");
    plant_old(d / dead, "dead");
    // Alive in another pid namespace: its pid means nothing here, its lock is held.
    const std::string alive = with_pid(own, "7");
    plant_old(d / alive, "alive");
    const int holder = ::open((d / alive).c_str(), O_RDONLY);
    REQUIRE(holder >= 0);
    REQUIRE(::flock(holder, LOCK_EX) == 0);
    // Just created by a process that has not locked it yet.
    const std::string young = with_pid(own, "8");
    std::ofstream(d / young) << "young";
    // Another boot's (or host's), a user's file of the old form, and other hidden files.
    const std::size_t boot_at = own.rfind('.', own.rfind(".noctmp") - 1) + 1;
    const std::string other_boot =
        ".pack." + std::string(8, own[boot_at] == 'f' ? 'e' : 'f') + "-999999-3.noctmp.nocpack";
    plant_old(d / other_boot, "another boot");
    plant_old(d / ".notes.tmp99999-1.txt", "a user's notes");
    plant_old(d / ".pack.tmp999999-3.nocpack", "another tool's");
    plant_old(d / ".keep.me", "not ours");
    // A symlink of the right form is not a file of ours.
    fs::create_symlink(d / ".keep.me", d / with_pid(own, "999998"));

    remove_stale_temporaries(d.string());
    CHECK_FALSE(fs::exists(d / dead));
    for (const std::string& stays : {alive, young, other_boot, std::string(".notes.tmp99999-1.txt"),
                                     std::string(".pack.tmp999999-3.nocpack"),
                                     std::string(".keep.me"), with_pid(own, "999998")}) {
        INFO(stays);
        CHECK(fs::exists(fs::symlink_status(d / stays)));
    }
    CHECK(test::file_contents(d / alive) == "alive");
    ::close(holder);
    // Its owner gone, the lock is free: now it is provably dead.
    remove_stale_temporaries(d.string());
    CHECK_FALSE(fs::exists(d / alive));
    CHECK(fs::exists(d / ".notes.tmp99999-1.txt"));
}

TEST_CASE("a folder whose file system is unknown is treated as shared", "[runtime][temporary]") {
    CHECK(detail::on_network_file_system("/no/such/folder/anywhere"));
    CHECK_FALSE(detail::on_network_file_system("/proc")); // procfs is this machine's own
}

TEST_CASE("temporaries and atomic outputs share one folder_of", "[runtime][temporary]") {
    // The folder a temporary is made in, swept and synced: one function for both files.
    CHECK(detail::folder_of("glyphs.nocpack") == ".");
    CHECK(detail::folder_of("out/glyphs.nocpack") == "out");
    CHECK(detail::folder_of("/abs/out/x.png") == "/abs/out");
    CHECK(detail::folder_of("/x.png") == "/");
}

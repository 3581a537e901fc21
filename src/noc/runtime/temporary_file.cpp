#include "noc/runtime/temporary_file.hpp"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <thread>
#include <tuple>
#include <unistd.h>

namespace fs = std::filesystem;

namespace noc {

using detail::folder_of;

namespace {

// The live temporaries and locks, in fixed storage a signal handler can walk without allocating.
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
std::atomic<bool> g_used[kSlots];
char g_paths[kSlots][kPathMax];

// A leftover younger than this is never swept: its owner may be between creating it and locking.
constexpr long kSweepMinAgeSeconds = 5;
constexpr const char* kTemporaryMark = ".noctmp";
constexpr std::size_t kBootTagLength = 8;

std::string errno_text() {
    return std::strerror(errno);
}

void remove_registered() {
    for (int i = 0; i < kSlots; ++i)
        if (g_used[i].load()) ::unlink(g_paths[i]);
}

// The first 8 hex digits of this boot's id (Linux), else of the host id: with the pid it names a
// process of this machine's current boot, so a name never collides with another host's or an
// earlier boot's.
const std::string& boot_tag() {
    static const std::string tag = [] {
        std::string t;
        if (std::FILE* f = std::fopen("/proc/sys/kernel/random/boot_id", "r")) {
            int c;
            while (t.size() < kBootTagLength && (c = std::fgetc(f)) != EOF)
                if (std::isxdigit(c)) t.push_back(static_cast<char>(std::tolower(c)));
            std::fclose(f);
        }
        if (t.size() != kBootTagLength) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%08lx", static_cast<unsigned long>(::gethostid()));
            t.assign(buf, kBootTagLength);
        }
        return t;
    }();
    return tag;
}

bool all_digits(const std::string& s, std::size_t from, std::size_t to) {
    if (to <= from || to - from > 12) return false;
    for (std::size_t i = from; i < to; ++i)
        if (s[i] < '0' || s[i] > '9') return false;
    return true;
}

// True when `name` is exactly ".stem.<boot>-<pid>-<n>.noctmp[.ext]" with this boot's tag.
bool is_own_temporary_name(const std::string& name) {
    if (name.size() < 2 || name[0] != '.') return false;
    const std::size_t mark = name.rfind(kTemporaryMark);
    if (mark == std::string::npos || mark == 0) return false;
    const std::string tail = name.substr(mark + std::strlen(kTemporaryMark));
    if (!tail.empty() && (tail[0] != '.' || tail.find('.', 1) != std::string::npos)) return false;
    const std::size_t dot = name.rfind('.', mark - 1);
    if (dot == std::string::npos || dot == 0) return false;
    const std::string id = name.substr(dot + 1, mark - dot - 1); // <boot>-<pid>-<n>
    if (id.size() < kBootTagLength + 4 || id.compare(0, kBootTagLength, boot_tag()) != 0 ||
        id[kBootTagLength] != '-')
        return false;
    const std::size_t dash = id.find('-', kBootTagLength + 1);
    return dash != std::string::npos && all_digits(id, kBootTagLength + 1, dash) &&
           all_digits(id, dash + 1, id.size());
}

bool same_file(const struct stat& a, const struct stat& b) {
    return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

void sync_folder(const std::string& folder) {
    int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd); // some file systems cannot sync folders (EINVAL): the rename still happened
    ::close(fd);
}

// Creates a fresh temporary beside `target`: its path and descriptor.
std::pair<std::string, int> create_exclusive(const std::string& target, const std::string& what) {
    for (int attempt = 0;; ++attempt) {
        std::string path = temporary_path_beside(target);
        int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd >= 0) return {path, fd};
        if (errno != EEXIST || attempt == 16)
            throw Error(ErrorKind::Io, target + ": cannot create " + what + " in " +
                                           folder_of(target) + ": " + errno_text());
    }
}

} // namespace

namespace detail {

std::string folder_of(const std::string& path) {
    fs::path p = fs::path(path).parent_path();
    return p.empty() ? std::string(".") : p.string();
}

int register_for_cleanup(const std::string& path) {
    if (path.size() >= kPathMax) return -1;
    for (int i = 0; i < kSlots; ++i) {
        bool expected = false;
        if (g_used[i].compare_exchange_strong(expected, true)) {
            std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
            return i;
        }
    }
    return -1; // more live files than slots: those are only removed by their owners
}

void unregister_for_cleanup(int slot) {
    if (slot >= 0) g_used[slot].store(false);
}

bool on_network_file_system(const std::string& folder) {
    struct statfs s {};
    if (::statfs(folder.c_str(), &s) != 0) return true; // unknown: treat as shared, sweep nothing
    switch (static_cast<unsigned long>(s.f_type)) {
    case 0x6969UL:     // NFS
    case 0x517BUL:     // SMB
    case 0xFF534D42UL: // CIFS
    case 0xFE534D42UL: // SMB2
    case 0x00C36400UL: // Ceph
    case 0x0BD00BD0UL: // Lustre
    case 0x47504653UL: // GPFS
    case 0x5346414FUL: // AFS
    case 0x65735546UL: // FUSE (sshfs, s3fs, ...)
    case 0x01021997UL: // 9p
    case 0x013111A8UL: // IBRIX
    case 0x19830326UL: // FhGFS / BeeGFS
        return true;
    default:
        return false;
    }
}

} // namespace detail

std::string temporary_path_beside(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    fs::path p(path);
    std::string name = "." + p.stem().string() + "." + boot_tag() + "-" +
                       std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                       kTemporaryMark + p.extension().string();
    return (p.parent_path() / name).string();
}

TemporaryFile::TemporaryFile(const std::string& target) {
    std::tie(path_, fd_) = create_exclusive(target, "a temporary file");
    // The lock is what tells a sweep this file is alive; nobody else can hold it yet.
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const std::string why = errno_text();
        ::unlink(path_.c_str());
        ::close(fd_);
        throw Error(ErrorKind::Io, target + ": cannot lock the temporary " + path_ + ": " + why);
    }
    slot_ = detail::register_for_cleanup(path_);
}

TemporaryFile::TemporaryFile(TemporaryFile&& o) noexcept
    : path_(std::move(o.path_)), fd_(o.fd_), slot_(o.slot_), moved_(o.moved_) {
    o.fd_ = -1;
    o.slot_ = -1;
    o.moved_ = true; // the moved-from object owns nothing
}

TemporaryFile::~TemporaryFile() {
    if (!moved_ && fd_ >= 0) {
        // Only the file this object created: a name someone replaced is not ours to remove.
        struct stat mine {
        }, named{};
        if (::fstat(fd_, &mine) == 0 && ::lstat(path_.c_str(), &named) == 0 &&
            same_file(mine, named))
            ::unlink(path_.c_str());
    }
    if (fd_ >= 0) ::close(fd_);
    detail::unregister_for_cleanup(slot_);
}

void TemporaryFile::move_onto(const std::string& target, ErrorKind kind) {
    auto fail = [&](const std::string& why) { throw Error(kind, target + ": " + why); };
    if (moved_ || fd_ < 0) fail("the temporary was already moved into place");
    if (::fsync(fd_) != 0 && errno != EINVAL) fail("cannot flush to disk: " + errno_text());
    struct stat mine {
    }, named{};
    if (::fstat(fd_, &mine) != 0 || ::lstat(path_.c_str(), &named) != 0 || !same_file(mine, named))
        fail("its temporary " + path_ +
             " was removed or replaced while it was written; nothing was moved into place");
    std::error_code ec;
    fs::rename(path_, target, ec);
    if (ec) fail("cannot move the finished file into place: " + ec.message());
    moved_ = true;
    detail::unregister_for_cleanup(slot_);
    slot_ = -1;
    ::close(fd_);
    fd_ = -1;
    sync_folder(folder_of(target)); // the rename itself survives a crash once this returns
}

int open_scratch_file_beside(const std::string& target, const std::string& what) {
    auto [path, fd] = create_exclusive(target, what);
    if (::unlink(path.c_str()) != 0) {
        const std::string why = errno_text();
        ::close(fd);
        throw Error(ErrorKind::Io, target + ": cannot unlink " + what + " " + path + ": " + why);
    }
    return fd;
}

void remove_stale_temporaries(const std::string& folder) {
    if (detail::on_network_file_system(folder)) return; // another host's may be alive there
    const std::time_t now = std::time(nullptr);
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string path = it->path().string();
        if (!is_own_temporary_name(it->path().filename().string())) continue;
        struct stat named {};
        if (::lstat(path.c_str(), &named) != 0 || !S_ISREG(named.st_mode) ||
            now - named.st_mtime < kSweepMinAgeSeconds)
            continue;
        int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) continue;
        struct stat opened {};
        // A lock taken means its owner is gone (locks die with their process).
        if (::fstat(fd, &opened) == 0 && same_file(opened, named) &&
            ::flock(fd, LOCK_EX | LOCK_NB) == 0)
            ::unlink(path.c_str());
        ::close(fd);
    }
}

void install_temporary_cleanup() {
    // The signals are blocked in this thread, and so in every thread started after it (PoCL's
    // workers), and taken by one thread with sigwait: a handler would not do, since LLVM (loaded
    // by PoCL) installs its own over it and does not pass SIGQUIT on.
    static std::once_flag once;
    std::call_once(once, [] {
        sigset_t set;
        sigemptyset(&set);
        for (int sig : {SIGINT, SIGTERM, SIGQUIT, SIGHUP})
            sigaddset(&set, sig);
        pthread_sigmask(SIG_BLOCK, &set, nullptr);
        std::thread([set] {
            int sig = 0;
            while (sigwait(&set, &sig) != 0) {
            }
            remove_registered();
            // End the process as the signal would have: its default action, from this thread.
            std::signal(sig, SIG_DFL);
            sigset_t one;
            sigemptyset(&one);
            sigaddset(&one, sig);
            pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
            std::raise(sig);
        }).detach();
    });
}

} // namespace noc

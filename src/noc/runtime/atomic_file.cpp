#include "noc/runtime/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <pthread.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace noc {

namespace {

// The live temporaries, in fixed storage a signal handler can walk without allocating.
constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
std::atomic<bool> g_used[kSlots];
char g_paths[kSlots][kPathMax];

int register_temporary(const std::string& path) {
    if (path.size() >= kPathMax) return -1;
    for (int i = 0; i < kSlots; ++i) {
        bool expected = false;
        if (g_used[i].compare_exchange_strong(expected, true)) {
            std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
            return i;
        }
    }
    return -1; // more live outputs than slots: those are only removed by their owners
}

void unregister_temporary(int slot) {
    if (slot >= 0) g_used[slot].store(false);
}

void remove_live_temporaries() {
    for (int i = 0; i < kSlots; ++i)
        if (g_used[i].load()) ::unlink(g_paths[i]);
}

std::string errno_text() {
    return std::strerror(errno);
}

// fsync of a file or folder by path; false (errno set) on failure.
bool sync_path(const std::string& path, bool folder) {
    int fd = ::open(path.c_str(), folder ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
    if (fd < 0) return false;
    bool ok = ::fsync(fd) == 0 || errno == EINVAL; // some file systems cannot sync folders
    ::close(fd);
    return ok;
}

std::string folder_of(const std::string& path) {
    fs::path p = fs::path(path).parent_path();
    return p.empty() ? std::string(".") : p.string();
}

// The pid in a temporary's name ".stem.tmp<pid>-<n>.ext", or 0 when it is not one.
long temporary_owner(const std::string& name) {
    if (name.empty() || name[0] != '.') return 0;
    std::size_t at = name.rfind(".tmp");
    if (at == std::string::npos) return 0;
    std::size_t dash = name.find('-', at + 4);
    if (dash == std::string::npos || dash == at + 4) return 0;
    long pid = 0;
    for (std::size_t i = at + 4; i < dash; ++i) {
        if (name[i] < '0' || name[i] > '9' || pid > 100000000) return 0;
        pid = pid * 10 + (name[i] - '0');
    }
    return pid;
}

} // namespace

std::string temporary_path_beside(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    fs::path p(path);
    std::string name = "." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter++) + p.extension().string();
    return (p.parent_path() / name).string();
}

void remove_stale_temporaries(const std::string& folder) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        long pid = temporary_owner(it->path().filename().string());
        if (pid <= 0 || pid == ::getpid()) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue; // alive
        std::error_code rm;
        if (it->is_regular_file(rm)) fs::remove(it->path(), rm);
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
            remove_live_temporaries();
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

void check_output_folder(const std::string& folder, bool create) {
    std::error_code ec;
    if (create) fs::create_directories(folder, ec);
    if (ec) throw Error(ErrorKind::Io, folder + ": cannot create the folder: " + ec.message());
    if (!fs::is_directory(folder, ec))
        throw Error(ErrorKind::Io,
                    folder + ": " +
                        (fs::exists(folder, ec) ? "is not a folder" : "the folder does not exist"));
    PendingOutput probe((fs::path(folder) / ".noc-write-test").string());
}

PendingOutput::PendingOutput(std::string path, const std::vector<std::string>& inputs,
                             bool create_folders)
    : path_(std::move(path)) {
    auto fail = [&](const std::string& why) { throw Error(ErrorKind::Io, path_ + ": " + why); };
    if (path_.empty()) throw Error(ErrorKind::Io, "an output path is empty");
    std::error_code ec;
    const std::string folder = folder_of(path_);
    if (create_folders) {
        fs::create_directories(folder, ec);
        if (ec) fail("cannot create the folder " + folder + ": " + ec.message());
    }
    if (!fs::is_directory(folder, ec))
        fail(fs::exists(folder, ec) ? folder + " is not a folder"
                                    : "the folder " + folder + " does not exist");
    if (fs::is_directory(path_, ec)) fail("is a folder, not a file");
    for (const std::string& in : inputs)
        if (fs::exists(in, ec) && fs::exists(path_, ec) && fs::equivalent(in, path_, ec))
            fail("is also an input of this command; write the output elsewhere");
    remove_stale_temporaries(folder);
    temporary_ = temporary_path_beside(path_);
    int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0) fail("cannot create a file in " + folder + ": " + errno_text());
    ::close(fd);
    slot_ = register_temporary(temporary_);
}

PendingOutput::PendingOutput(PendingOutput&& o) noexcept
    : path_(std::move(o.path_)), temporary_(std::move(o.temporary_)), slot_(o.slot_),
      committed_(o.committed_) {
    o.slot_ = -1;
    o.committed_ = true; // the moved-from object owns nothing
}

PendingOutput::~PendingOutput() {
    if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
    unregister_temporary(slot_);
}

void PendingOutput::commit(const void* data, std::size_t size, ErrorKind kind) {
    commit_with(
        [&](const std::string& tmp) {
            int fd = ::open(tmp.c_str(), O_WRONLY | O_TRUNC);
            if (fd < 0) throw Error(kind, path_ + ": cannot write: " + errno_text());
            const char* p = static_cast<const char*>(data);
            std::size_t left = size;
            while (left > 0) {
                ssize_t n = ::write(fd, p, left);
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0) {
                    std::string why = n < 0 ? errno_text() : "nothing written";
                    ::close(fd);
                    throw Error(kind, path_ + ": write failed after " +
                                          std::to_string(size - left) + " of " +
                                          std::to_string(size) + " bytes: " + why);
                }
                p += n;
                left -= static_cast<std::size_t>(n);
            }
            if (::close(fd) != 0) throw Error(kind, path_ + ": write failed: " + errno_text());
        },
        kind);
}

void PendingOutput::commit_with(const std::function<void(const std::string&)>& write,
                                ErrorKind kind) {
    if (committed_) throw Error(kind, path_ + ": already written");
    write(temporary_); // on a throw, the destructor removes the temporary
    finish(kind);
}

void PendingOutput::finish(ErrorKind kind) {
    if (!sync_path(temporary_, false))
        throw Error(kind, path_ + ": cannot flush to disk: " + errno_text());
    move_into_place(temporary_, path_, kind);
    committed_ = true;
    unregister_temporary(slot_);
    slot_ = -1;
}

void move_into_place(const std::string& tmp, const std::string& path, ErrorKind kind) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        std::string why = ec.message();
        fs::remove(tmp, ec);
        throw Error(kind, path + ": cannot move the finished file into place: " + why);
    }
    sync_path(folder_of(path), true); // the rename itself survives a crash once this returns
}

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
    PendingOutput(path).commit(data, size);
}

} // namespace noc

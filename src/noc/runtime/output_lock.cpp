#include "noc/runtime/output_lock.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/temporary_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <set>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace noc {

namespace {

// The lock files this process holds: flock conflicts between two descriptors of one process too,
// and that case deserves its own message.
std::mutex g_held_mutex;
std::set<std::string> g_held;

std::string held_key(const std::string& lock_path) {
    std::error_code ec;
    fs::path abs = fs::absolute(lock_path, ec);
    return (ec ? fs::path(lock_path) : abs).lexically_normal().string();
}

} // namespace

std::string OutputLock::path_for(const std::string& output) {
    fs::path p(output);
    return (p.parent_path() / ("." + p.filename().string() + ".noclock")).string();
}

OutputLock::OutputLock(const std::string& output) : path_(path_for(output)) {
    auto fail = [&](const std::string& why) { throw Error(ErrorKind::Io, output + ": " + why); };
    {
        std::lock_guard<std::mutex> guard(g_held_mutex);
        if (!g_held.insert(held_key(path_)).second)
            fail("is named as two outputs of this command; give each output its own path");
    }
    try {
        // A holder may remove the file between our open and our lock: then the lock we got is on
        // a file nobody else will see, so open again until the locked file is the one named.
        for (int attempt = 0;; ++attempt) {
            fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
            if (fd_ < 0) fail("cannot create its lock file " + path_ + ": " + std::strerror(errno));
            if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
                const int err = errno;
                ::close(fd_);
                fd_ = -1;
                if (err == EWOULDBLOCK)
                    fail("another noc process is writing this output (it holds " + path_ +
                         "); wait for it to finish or write elsewhere");
                fail("cannot lock " + path_ + ": " + std::strerror(err));
            }
            struct stat locked {
            }, named{};
            if (::fstat(fd_, &locked) == 0 && ::lstat(path_.c_str(), &named) == 0 &&
                locked.st_dev == named.st_dev && locked.st_ino == named.st_ino)
                break;
            ::close(fd_);
            fd_ = -1;
            if (attempt == 16) fail("its lock file " + path_ + " keeps being replaced");
        }
    } catch (...) {
        std::lock_guard<std::mutex> guard(g_held_mutex);
        g_held.erase(held_key(path_));
        throw;
    }
    slot_ = detail::register_for_cleanup(path_);
}

OutputLock::OutputLock(OutputLock&& o) noexcept
    : path_(std::move(o.path_)), fd_(o.fd_), slot_(o.slot_) {
    o.fd_ = -1;
    o.slot_ = -1;
}

OutputLock::~OutputLock() {
    release();
}

void OutputLock::release() {
    if (fd_ < 0) return;
    // Removed while still locked: a process that opened it meanwhile finds the name gone or
    // another file there, and opens again.
    ::unlink(path_.c_str());
    detail::unregister_for_cleanup(slot_);
    ::close(fd_);
    fd_ = -1;
    slot_ = -1;
    std::lock_guard<std::mutex> guard(g_held_mutex);
    g_held.erase(held_key(path_));
}

} // namespace noc

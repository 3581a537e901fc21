#include "noc/runtime/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace noc {

using detail::folder_of;

namespace {

// The checks a reservation makes before it takes the output's lock; returns `path`.
std::string checked_output(std::string path, const std::vector<std::string>& inputs,
                           bool create_folders) {
    auto fail = [&](const std::string& why) { throw Error(ErrorKind::Io, path + ": " + why); };
    if (path.empty()) throw Error(ErrorKind::Io, "an output path is empty");
    std::error_code ec;
    const std::string folder = folder_of(path);
    if (create_folders) {
        fs::create_directories(folder, ec);
        if (ec) fail("cannot create the folder " + folder + ": " + ec.message());
    }
    if (!fs::is_directory(folder, ec))
        fail(fs::exists(folder, ec) ? folder + " is not a folder"
                                    : "the folder " + folder + " does not exist");
    if (fs::is_directory(path, ec)) fail("is a folder, not a file");
    for (const std::string& in : inputs)
        if (fs::exists(in, ec) && fs::exists(path, ec) && fs::equivalent(in, path, ec))
            fail("is also an input of this command; write the output elsewhere");
    return path;
}

// Sweeps the output's folder of dead temporaries before this one is made; returns `path`.
const std::string& swept(const std::string& path) {
    remove_stale_temporaries(folder_of(path));
    return path;
}

} // namespace

void check_output_folder(const std::string& folder, bool create) {
    std::error_code ec;
    if (create) fs::create_directories(folder, ec);
    if (ec) throw Error(ErrorKind::Io, folder + ": cannot create the folder: " + ec.message());
    if (!fs::is_directory(folder, ec))
        throw Error(ErrorKind::Io,
                    folder + ": " +
                        (fs::exists(folder, ec) ? "is not a folder" : "the folder does not exist"));
    TemporaryFile probe((fs::path(folder) / ".noc-write-test").string());
}

PendingOutput::PendingOutput(std::string path, const std::vector<std::string>& inputs,
                             bool create_folders)
    : path_(checked_output(std::move(path), inputs, create_folders)), lock_(path_),
      temporary_(swept(path_)) {}

PendingOutput::PendingOutput(PendingOutput&& o) noexcept
    : path_(std::move(o.path_)), lock_(std::move(o.lock_)), temporary_(std::move(o.temporary_)),
      committed_(o.committed_) {
    o.committed_ = true; // the moved-from object owns nothing
}

PendingOutput::~PendingOutput() = default; // the temporary goes unless moved, then the lock

void PendingOutput::commit(const void* data, std::size_t size, ErrorKind kind) {
    commit_with(
        [&](const std::string&) {
            // Through the descriptor the temporary was created with: no name is opened again.
            const int fd = temporary_.fd();
            if (::ftruncate(fd, 0) != 0)
                throw Error(kind, path_ + ": cannot write: " + std::strerror(errno));
            const char* p = static_cast<const char*>(data);
            std::size_t left = size;
            off_t at = 0;
            while (left > 0) {
                ssize_t n = ::pwrite(fd, p, left, at);
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0) {
                    std::string why = n < 0 ? std::strerror(errno) : "nothing written";
                    throw Error(kind, path_ + ": write failed after " +
                                          std::to_string(size - left) + " of " +
                                          std::to_string(size) + " bytes: " + why);
                }
                p += n;
                at += n;
                left -= static_cast<std::size_t>(n);
            }
        },
        kind);
}

void PendingOutput::commit_with(const std::function<void(const std::string&)>& write,
                                ErrorKind kind) {
    if (committed_) throw Error(kind, path_ + ": already written");
    write(temporary_.path()); // on a throw, the destructor removes the temporary
    temporary_.move_onto(path_, kind);
    committed_ = true;
    lock_.release(); // written: the next writer may have it
}

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
    PendingOutput(path).commit(data, size);
}

} // namespace noc

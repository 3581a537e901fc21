#include "noc/runtime/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace noc {

std::string temporary_path_beside(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path p(path);
    std::string name = "." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter++) + p.extension().string();
    return (p.parent_path() / name).string();
}

void move_into_place(const std::string& tmp, const std::string& path, ErrorKind kind) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (!ec) return;
    std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw Error(kind, path + ": cannot move the finished file into place: " + why);
}

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
    std::string tmp = temporary_path_beside(path);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw Error(ErrorKind::Io, path + ": cannot create temporary file " + tmp + ": " +
                                           std::strerror(errno));
        out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
        out.flush();
        bool ok = static_cast<bool>(out);
        out.close();
        if (!ok || out.fail()) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw Error(ErrorKind::Io, path + ": write failed");
        }
    }
    move_into_place(tmp, path, ErrorKind::Io);
}

} // namespace noc

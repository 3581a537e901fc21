#include "noc/runtime/bounded_file.hpp"

#include "noc/runtime/errors.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>

namespace noc {

void require_regular_file(const std::string& path, const std::string& what, ErrorKind missing) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) throw Error(missing, path + ": " + what + " not found");
    // Not a FIFO, a device or a folder: reading those can block forever, and they have no size
    // to bound.
    if (!fs::is_regular_file(st))
        throw Error(ErrorKind::InvalidArgument,
                    path + ": the " + what + " is not a regular file (" +
                        (fs::is_directory(st)                                 ? "a folder"
                         : fs::is_fifo(st)                                    ? "a FIFO or pipe"
                         : fs::is_character_file(st) || fs::is_block_file(st) ? "a device"
                         : fs::is_socket(st)                                  ? "a socket"
                                             : "not a plain file") +
                        ")");
}

std::string read_bounded_file(const std::string& path, std::size_t limit, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    require_regular_file(path, what);
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) throw Error(ErrorKind::Io, path + ": cannot read the " + what + ": " + ec.message());
    if (size > limit)
        throw Error(ErrorKind::InvalidArgument,
                    path + ": " + what + " larger than " + std::to_string(limit) + " bytes");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(ErrorKind::FileNotFound, path + ": cannot open the " + what);
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size)
        throw Error(ErrorKind::Io, path + ": short read");
    return text;
}

} // namespace noc

#include "noc/runtime/bounded_file.hpp"

#include "noc/runtime/errors.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>

namespace noc {

std::string read_bounded_file(const std::string& path, std::size_t limit, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw Error(ErrorKind::FileNotFound, path + ": " + what + " not found");
    // Not a FIFO, a device or a folder: those have no size to bound.
    if (!fs::is_regular_file(path, ec))
        throw Error(ErrorKind::InvalidArgument, path + ": the " + what + " is not a regular file");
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

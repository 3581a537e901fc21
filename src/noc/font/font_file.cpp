#include "noc/font/font_file.hpp"

#include "noc/runtime/errors.hpp"

#include <filesystem>
#include <fstream>

namespace noc {

std::vector<std::uint8_t> read_font_file(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(ErrorKind::FileNotFound, path + ": font file not found");
    if (fs::is_directory(path, ec))
        throw Error(ErrorKind::NotAFont, path + ": is a directory, not a font file");
    if (!fs::is_regular_file(path, ec)) // a FIFO or device would block or stream
        throw Error(ErrorKind::NotAFont, path + ": is not a regular file");
    std::uint64_t size = fs::file_size(path, ec);
    if (ec) throw Error(ErrorKind::FileNotFound, path + ": cannot read: " + ec.message());
    if (size > kMaxFontFileBytes)
        throw Error(ErrorKind::InvalidArgument,
                    path + ": " + std::to_string(size) + " bytes, larger than the " +
                        std::to_string(kMaxFontFileBytes >> 20) + " MiB a font may have");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(ErrorKind::FileNotFound, path + ": cannot open font file");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
    if (static_cast<std::uint64_t>(in.gcount()) != size)
        throw Error(ErrorKind::Io, path + ": read " + std::to_string(in.gcount()) + " of " +
                                       std::to_string(size) + " bytes");
    if (bytes.empty()) throw Error(ErrorKind::NotAFont, path + ": no font data (0 bytes)");
    return bytes;
}

} // namespace noc

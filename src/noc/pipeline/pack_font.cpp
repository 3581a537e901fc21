#include "noc/pipeline/pack_font.hpp"

#include "noc/font/font_file.hpp"
#include "noc/font/sha256.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/text_checks.hpp"

#include <algorithm>
#include <filesystem>

namespace noc {

std::string find_pack_font(const NocPack& pack, const std::string& pack_path,
                           const std::string& font_option) {
    if (!font_option.empty()) return font_option;
    if (!pack.font_file.empty()) return {};
    namespace fs = std::filesystem;
    // font_name is one plain path component (checked when the pack is read).
    const fs::path dir = fs::path(pack_path).parent_path();
    for (const char* ext : {".ttf", ".otf", ".ttc", ".woff", ".woff2", ".pfb", ".t1"}) {
        fs::path p = dir / (pack.font_name + ext);
        std::error_code ec;
        if (fs::exists(p, ec)) return p.string();
    }
    throw Error(ErrorKind::FileNotFound,
                pack_path + ": the pack embeds no font and there is no " +
                    printable(pack.font_name) +
                    ".ttf/.otf/.ttc/.woff/.woff2/.pfb/.t1 beside it for shaping; pass "
                    "--font FILE");
}

namespace {

// Why `bytes` are not the pack's font ("" when they are, or the pack records no hash).
std::string hash_mismatch(const NocPack& pack, const std::string& pack_label,
                          const std::vector<std::uint8_t>& bytes, const std::string& font_label) {
    if (!pack.has_font_identity) return {};
    const Sha256 have = sha256(bytes.data(), bytes.size());
    if (std::equal(have.begin(), have.end(), pack.font.sha256.begin())) return {};
    Sha256 want;
    std::copy(pack.font.sha256.begin(), pack.font.sha256.end(), want.begin());
    return font_label + ": not the font the pack was baked from (" + pack_label + "; SHA-256 " +
           sha256_hex(have) + ", " + std::to_string(bytes.size()) + " bytes; the pack's font " +
           printable(pack.font_name) + " has " + sha256_hex(want) + ", " +
           std::to_string(pack.font.file_size) + " bytes)";
}

} // namespace

void check_pack_font(const NocPack& pack, const std::string& pack_label,
                     const std::vector<std::uint8_t>& bytes, const std::string& font_label) {
    std::string why = hash_mismatch(pack, pack_label, bytes, font_label);
    if (!why.empty()) throw Error(ErrorKind::InvalidArgument, why);
}

namespace {

// The bytes of the font open_pack_font* opens, and its label; what is wrong with them in `why`.
struct PackFontBytes {
    std::vector<std::uint8_t> bytes;
    std::string label, why;
    int face = 0;
};

PackFontBytes pack_font_bytes(const NocPack& pack, const std::string& pack_path,
                              const std::string& font_path, int face_index) {
    PackFontBytes f;
    f.face = pack.has_font_identity ? static_cast<int>(pack.font.face_index) : face_index;
    if (font_path.empty() && pack.font_file.empty())
        throw Error(ErrorKind::FileNotFound, pack_path + ": the pack embeds no font");
    f.label = font_path.empty() ? pack_path + " (embedded font)" : font_path;
    f.bytes = font_path.empty() ? pack.font_file : read_font_file(font_path);
    // A file that is no font is reported as such, before the hash says it is another one;
    // embedded bytes are parsed only once their hash matched.
    f.why = hash_mismatch(pack, pack_path, f.bytes, f.label);
    if (font_path.empty() && !f.why.empty()) throw Error(ErrorKind::PackFormat, f.why);
    return f;
}

} // namespace

ShapingFont open_pack_font(const NocPack& pack, const std::string& pack_path,
                           const std::string& font_path, int face_index) {
    PackFontBytes f = pack_font_bytes(pack, pack_path, font_path, face_index);
    ShapingFont font(std::move(f.bytes), f.label, f.face);
    if (!f.why.empty()) throw Error(ErrorKind::InvalidArgument, f.why);
    return font;
}

FontFace open_pack_font_face(const NocPack& pack, const std::string& pack_path,
                             const std::string& font_path, int face_index) {
    PackFontBytes f = pack_font_bytes(pack, pack_path, font_path, face_index);
    FontFace font(std::move(f.bytes), f.label, f.face);
    if (!f.why.empty()) throw Error(ErrorKind::InvalidArgument, f.why);
    return font;
}

} // namespace noc

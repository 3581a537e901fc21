#include "noc/text/shaping_font.hpp"

#include "noc/font/font_file.hpp"
#include "noc/runtime/errors.hpp"

#include <hb.h>

namespace noc {

struct ShapingFont::Impl {
    std::vector<std::uint8_t> bytes; // HarfBuzz reads them in place
    std::string label;
    int face_index = 0;
    unsigned upem = 0;
    hb_blob_t* blob = nullptr;
    hb_face_t* face = nullptr;
    hb_font_t* font = nullptr;
    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl() {
        if (font) hb_font_destroy(font);
        if (face) hb_face_destroy(face);
        if (blob) hb_blob_destroy(blob);
    }
};

ShapingFont::ShapingFont(std::vector<std::uint8_t> bytes, std::string label, int face_index)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.bytes = std::move(bytes);
    m.label = std::move(label);
    m.face_index = face_index;
    if (m.bytes.empty()) throw Error(ErrorKind::NotAFont, m.label + ": no font data (0 bytes)");
    if (m.bytes.size() > kMaxFontFileBytes)
        throw Error(ErrorKind::InvalidArgument, m.label + ": larger than a font may be");
    m.blob = hb_blob_create(reinterpret_cast<const char*>(m.bytes.data()),
                            static_cast<unsigned>(m.bytes.size()), HB_MEMORY_MODE_READONLY, nullptr,
                            nullptr);
    unsigned faces = hb_face_count(m.blob);
    if (faces == 0) throw Error(ErrorKind::NotAFont, m.label + ": not a font HarfBuzz can read");
    if (face_index < 0 || static_cast<unsigned>(face_index) >= faces)
        throw Error(ErrorKind::FaceIndex, m.label + ": face index " + std::to_string(face_index) +
                                              " is out of range (the file has " +
                                              std::to_string(faces) + ")");
    m.face = hb_face_create(m.blob, static_cast<unsigned>(face_index));
    m.upem = hb_face_get_upem(m.face);
    if (m.upem == 0) throw Error(ErrorKind::NotAFont, m.label + ": units per em is 0");
    m.font = hb_font_create(m.face);
    hb_font_set_scale(m.font, static_cast<int>(m.upem), static_cast<int>(m.upem));
}

ShapingFont ShapingFont::from_file(const std::string& path, int face_index) {
    return ShapingFont(read_font_file(path), path, face_index);
}

ShapingFont::~ShapingFont() = default;
ShapingFont::ShapingFont(ShapingFont&&) noexcept = default;
ShapingFont& ShapingFont::operator=(ShapingFont&&) noexcept = default;

const std::string& ShapingFont::label() const {
    return impl_->label;
}
int ShapingFont::face_index() const {
    return impl_->face_index;
}
unsigned ShapingFont::units_per_em() const {
    return impl_->upem;
}
hb_font_t* ShapingFont::hb() const {
    return impl_->font;
}

} // namespace noc

#include "noc/font/harfbuzz_font.hpp"

#include "noc/font/font_file.hpp"
#include "noc/font/freetype_face.hpp"
#include "noc/runtime/errors.hpp"

#include <hb-ft.h>
#include <hb.h>

namespace noc {

struct HarfBuzzFont::Impl {
    FT_Library library = nullptr; // only for a face read through FreeType
    hb_blob_t* blob = nullptr;
    hb_face_t* face = nullptr;
    hb_font_t* font = nullptr;
    unsigned upem = 0;
    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl() {
        if (font) hb_font_destroy(font); // releases its FreeType face before the library
        if (face) hb_face_destroy(face);
        if (blob) hb_blob_destroy(blob);
        if (library) FT_Done_FreeType(library);
    }

    void open_sfnt(const std::string& label, int face_index, unsigned faces) {
        if (static_cast<unsigned>(face_index) >= faces)
            throw Error(ErrorKind::FaceIndex, label + ": face index " + std::to_string(face_index) +
                                                  " is out of range (the file has " +
                                                  std::to_string(faces) + ")");
        face = hb_face_create(blob, static_cast<unsigned>(face_index));
        upem = hb_face_get_upem(face);
        if (upem == 0) throw Error(ErrorKind::NotAFont, label + ": units per em is 0");
        font = hb_font_create(face);
        hb_font_set_scale(font, static_cast<int>(upem), static_cast<int>(upem));
    }

    // hb-ft reports FreeType's 26.6 values (advances, extents) as they are: sized so that one
    // font unit scales to 1/64 pixel, they are font units.
    void open_freetype(const std::vector<std::uint8_t>& bytes, const std::string& label,
                       int face_index) {
        if (FT_Init_FreeType(&library)) throw Error(ErrorKind::FontData, "cannot start FreeType");
        FT_Face ft = open_freetype_face(library, bytes, label, face_index);
        upem = ft->units_per_EM;
        const char* why = upem == 0 ? "units per em is 0"
                          : FT_Set_Char_Size(ft, 0, static_cast<FT_F26Dot6>(upem), 72, 72)
                              ? "FreeType cannot scale it"
                              : nullptr;
        if (why) {
            FT_Done_Face(ft);
            throw Error(ErrorKind::NotAFont, label + ": " + why);
        }
        font = hb_ft_font_create_referenced(ft); // takes its own reference
        FT_Done_Face(ft);
        hb_ft_font_set_load_flags(font, FT_LOAD_NO_HINTING);
        hb_font_set_scale(font, static_cast<int>(upem), static_cast<int>(upem));
    }
};

HarfBuzzFont::HarfBuzzFont(const std::vector<std::uint8_t>& bytes, const std::string& label,
                           int face_index)
    : impl_(std::make_unique<Impl>()) {
    if (bytes.empty()) throw Error(ErrorKind::NotAFont, label + ": no font data (0 bytes)");
    if (bytes.size() > kMaxFontFileBytes)
        throw Error(ErrorKind::InvalidArgument, label + ": larger than a font may be");
    if (face_index < 0)
        throw Error(ErrorKind::FaceIndex,
                    label + ": face index " + std::to_string(face_index) + " is negative");
    Impl& m = *impl_;
    m.blob = hb_blob_create(reinterpret_cast<const char*>(bytes.data()),
                            static_cast<unsigned>(bytes.size()), HB_MEMORY_MODE_READONLY, nullptr,
                            nullptr);
    const unsigned faces = hb_face_count(m.blob);
    if (faces > 0)
        m.open_sfnt(label, face_index, faces);
    else
        m.open_freetype(bytes, label, face_index);
}

HarfBuzzFont::~HarfBuzzFont() = default;
HarfBuzzFont::HarfBuzzFont(HarfBuzzFont&&) noexcept = default;
HarfBuzzFont& HarfBuzzFont::operator=(HarfBuzzFont&&) noexcept = default;

hb_font_t* HarfBuzzFont::get() const {
    return impl_->font;
}
unsigned HarfBuzzFont::units_per_em() const {
    return impl_->upem;
}
bool HarfBuzzFont::through_freetype() const {
    return impl_->library != nullptr;
}

} // namespace noc

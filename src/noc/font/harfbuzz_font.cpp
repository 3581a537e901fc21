#include "noc/font/harfbuzz_font.hpp"

#include "noc/font/font_file.hpp"
#include "noc/runtime/errors.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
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
        FT_Face ft = nullptr;
        auto fail = [&](ErrorKind kind, const std::string& why) {
            if (ft) FT_Done_Face(ft);
            throw Error(kind, label + ": " + why);
        };
        if (FT_New_Memory_Face(library, bytes.data(), static_cast<FT_Long>(bytes.size()), -1, &ft))
            fail(ErrorKind::NotAFont, "not a font HarfBuzz or FreeType can read");
        const long faces = ft->num_faces;
        FT_Done_Face(ft);
        ft = nullptr;
        if (face_index >= faces)
            fail(ErrorKind::FaceIndex, "face index " + std::to_string(face_index) +
                                           " is out of range (the file has " +
                                           std::to_string(faces) + ")");
        if (FT_New_Memory_Face(library, bytes.data(), static_cast<FT_Long>(bytes.size()),
                               face_index, &ft))
            fail(ErrorKind::NotAFont, "FreeType cannot open face " + std::to_string(face_index));
        if (!FT_IS_SCALABLE(ft) || ft->units_per_EM == 0)
            fail(ErrorKind::NotAFont, "has no scalable outlines");
        FT_Select_Charmap(ft, FT_ENCODING_UNICODE); // as FontFace does: the same glyphs
        upem = ft->units_per_EM;
        if (FT_Set_Char_Size(ft, 0, static_cast<FT_F26Dot6>(upem), 72, 72))
            fail(ErrorKind::NotAFont, "FreeType cannot scale it");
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

#pragma once
// Internal to the font stage (FreeType types): opening a face from a font file's bytes, shared by
// FontFace and the FreeType route of HarfBuzzFont, so both accept and refuse the same files.
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

// FreeType's message for `e` and its code ("unknown file format (FreeType error 0x02)").
std::string freetype_error(FT_Error e);

// Face `face_index` of `bytes` (read in place: they must outlive the face) with `library`,
// scalable, its Unicode charmap selected where it has one. Throws FaceIndex or NotAFont naming
// `label`; the caller owns the face (FT_Done_Face).
FT_Face open_freetype_face(FT_Library library, const std::vector<std::uint8_t>& bytes,
                           const std::string& label, int face_index);

} // namespace noc

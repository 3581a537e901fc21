#include "noc/font/freetype_face.hpp"

#include "noc/runtime/errors.hpp"

#include <cstdio>

namespace noc {

namespace {

// FreeType's own error messages (its error list expanded into a table: FT_Error_String is
// empty unless FreeType was built with error strings, which Debian's is not).
#undef FTERRORS_H_
#define FT_ERRORDEF(e, v, s) {v, s},
#define FT_ERROR_START_LIST {
#define FT_ERROR_END_LIST                                                                          \
    { 0, nullptr }                                                                                 \
    }                                                                                              \
    ;
const struct {
    int code;
    const char* message;
} kFreeTypeErrors[] =
#include FT_ERRORS_H

} // namespace

std::string freetype_error(FT_Error e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "FreeType error 0x%02X", static_cast<unsigned>(e));
    for (const auto& entry : kFreeTypeErrors)
        if (entry.message && entry.code == e) return std::string(entry.message) + " (" + buf + ")";
    return buf;
}

FT_Face open_freetype_face(FT_Library library, const std::vector<std::uint8_t>& bytes,
                           const std::string& label, int face_index) {
    if (face_index < 0)
        throw Error(ErrorKind::FaceIndex,
                    label + ": face index " + std::to_string(face_index) + " is negative");
    auto new_face = [&](FT_Long index, FT_Face* face) {
        return FT_New_Memory_Face(library, bytes.data(), static_cast<FT_Long>(bytes.size()), index,
                                  face);
    };
    // Index -1 only asks how many faces the file holds.
    FT_Face face = nullptr;
    FT_Error e = new_face(-1, &face);
    if (e) {
        if (e == FT_Err_Unknown_File_Format || e == FT_Err_Invalid_File_Format)
            throw Error(ErrorKind::NotAFont,
                        label + ": not a font file FreeType can read (" + freetype_error(e) + ")");
        throw Error(ErrorKind::NotAFont,
                    label + ": cannot open as a font (" + freetype_error(e) + ")");
    }
    const long faces = face->num_faces;
    FT_Done_Face(face);
    if (face_index >= faces)
        throw Error(ErrorKind::FaceIndex, label + ": face index " + std::to_string(face_index) +
                                              " is out of range (the file has " +
                                              std::to_string(faces) + " face" +
                                              (faces == 1 ? "" : "s") + ")");
    e = new_face(face_index, &face);
    if (e) throw Error(ErrorKind::NotAFont, label + ": cannot open face: " + freetype_error(e));
    if (!FT_IS_SCALABLE(face)) {
        FT_Done_Face(face);
        throw Error(ErrorKind::NotAFont, label + ": has no scalable outlines");
    }
    FT_Select_Charmap(face, FT_ENCODING_UNICODE); // keep the default if there is none
    return face;
}

} // namespace noc

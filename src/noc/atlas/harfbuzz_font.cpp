#include "noc/atlas/harfbuzz_font.hpp"

#include "noc/runtime/errors.hpp"

namespace noc {

HbFont open_hb_font(const std::string& path, int face_index) {
    hb_blob_t* blob = hb_blob_create_from_file_or_fail(path.c_str());
    if (!blob) throw Error(ErrorKind::FileNotFound, path + ": cannot read the font file");
    unsigned faces = hb_face_count(blob);
    if (faces == 0) {
        hb_blob_destroy(blob);
        throw Error(ErrorKind::NotAFont, path + ": not a font HarfBuzz can read");
    }
    if (face_index < 0 || static_cast<unsigned>(face_index) >= faces) {
        hb_blob_destroy(blob);
        throw Error(ErrorKind::FaceIndex, path + ": face index " + std::to_string(face_index) +
                                              " is out of range (the file has " +
                                              std::to_string(faces) + ")");
    }
    hb_face_t* face = hb_face_create(blob, static_cast<unsigned>(face_index));
    hb_blob_destroy(blob); // the face holds its own reference
    HbFont font(hb_font_create(face));
    int upem = static_cast<int>(hb_face_get_upem(face));
    hb_face_destroy(face);
    hb_font_set_scale(font.get(), upem, upem);
    return font;
}

} // namespace noc

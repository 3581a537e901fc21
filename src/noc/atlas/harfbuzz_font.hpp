#pragma once
// An hb_font_t for one face of a font file at a scale of one unit per font unit, owned; the
// atlas stage's only way into HarfBuzz. Throws FileNotFound, NotAFont or FaceIndex.
#include <hb.h>

#include <memory>
#include <string>

namespace noc {

struct HbFontDeleter {
    void operator()(hb_font_t* f) const { hb_font_destroy(f); }
};
using HbFont = std::unique_ptr<hb_font_t, HbFontDeleter>;

HbFont open_hb_font(const std::string& font_path, int face_index);

} // namespace noc

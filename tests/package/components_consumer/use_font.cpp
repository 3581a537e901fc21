// noc::font: FreeType and HarfBuzz open the font and load an outline.
#include "common.hpp"
#include "noc/font/font_face.hpp"

int run(const std::string&, const std::string& font, const std::string&) {
    const noc::FontFace face(font);
    const noc::GlyphOutline a = face.load_char(U'a');
    std::printf("font: %s, %ld glyphs, %d units an em\n", face.family().c_str(), face.glyph_count(),
                face.units_per_em());
    (void)a;
    return face.glyph_count() > 0 ? 0 : 1;
}

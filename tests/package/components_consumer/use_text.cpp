// noc::text: shapes a word with the font (HarfBuzz, through noc::font) into the pack's glyphs.
#include "common.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/text/text_layout.hpp"

int run(const std::string& pack, const std::string& font, const std::string&) {
    noc::TextStyle style;
    style.size_px = 32;
    const noc::TextLayout layout = noc::layout_text(font, 0, noc::read_nocpack(pack), "abc", style);
    std::printf("text: %zu glyphs shaped, %g px wide\n", layout.instances.size(), layout.advance);
    return layout.instances.size() == 3 ? 0 : 1;
}

#pragma once
// HarfBuzz as the tests' independent reference for advances: the total x advance of `text`
// shaped with the font's default features, in the font's scale.
#include <hb.h>

#include <string>

namespace noc::test {

inline double shaped_advance(hb_font_t* font, const std::string& text) {
    hb_buffer_t* buf = hb_buffer_create();
    hb_buffer_add_utf8(buf, text.c_str(), -1, 0, -1);
    hb_buffer_guess_segment_properties(buf);
    hb_shape(font, buf, nullptr, 0);
    unsigned n = 0;
    hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &n);
    double total = 0;
    for (unsigned i = 0; i < n; ++i)
        total += pos[i].x_advance;
    hb_buffer_destroy(buf);
    return total;
}

} // namespace noc::test

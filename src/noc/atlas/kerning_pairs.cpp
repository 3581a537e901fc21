#include "noc/atlas/kerning_pairs.hpp"

#include "noc/text/shaping_font.hpp"

#include <hb.h>

#include <array>

namespace noc {

std::vector<KerningPair> kerning_pairs(const ShapingFont& shaping,
                                       const std::vector<KerningGlyph>& glyphs, bool* truncated) {
    hb_font_t* font = shaping.hb();
    std::vector<KerningGlyph> set;
    for (const KerningGlyph& g : glyphs)
        if (g.codepoint != 0 && set.size() < kMaxKerningGlyphs) set.push_back(g);
    std::size_t with_cp = 0;
    for (const KerningGlyph& g : glyphs)
        with_cp += g.codepoint != 0;
    if (truncated) *truncated = with_cp > set.size();
    std::array<hb_feature_t, 4> features{};
    const char* names[] = {"kern", "-liga", "-clig", "-calt"};
    for (std::size_t i = 0; i < features.size(); ++i)
        hb_feature_from_string(names[i], -1, &features[i]);
    hb_buffer_t* buf = hb_buffer_create();
    std::vector<KerningPair> out;
    for (const KerningGlyph& a : set) {
        const double nominal = hb_font_get_glyph_h_advance(font, a.glyph_index);
        for (const KerningGlyph& b : set) {
            hb_buffer_clear_contents(buf);
            const std::uint32_t text[2] = {a.codepoint, b.codepoint};
            hb_buffer_add_utf32(buf, text, 2, 0, 2);
            hb_buffer_set_direction(buf, HB_DIRECTION_LTR);
            hb_buffer_guess_segment_properties(buf);
            hb_shape(font, buf, features.data(), static_cast<unsigned>(features.size()));
            unsigned n = 0;
            const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &n);
            const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &n);
            // Only a pair shaped into the two nominal glyphs is a kerning pair.
            if (n != 2 || info[0].codepoint != a.glyph_index || info[1].codepoint != b.glyph_index)
                continue;
            double k = pos[0].x_advance - nominal;
            if (k != 0) out.push_back({a.codepoint, b.codepoint, k});
        }
    }
    hb_buffer_destroy(buf);
    return out;
}

} // namespace noc

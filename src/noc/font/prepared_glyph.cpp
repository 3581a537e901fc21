#include "noc/font/prepared_glyph.hpp"

namespace noc {

PreparedGlyph prepare_glyph(GlyphOutline outline, int size, double margin) {
    PreparedGlyph g;
    g.fit = fit_glyph(outline.bounds, size, margin);
    // Cubic tolerance in texels, scaled with the grid so it stays ~1.6e-6 of the glyph box.
    PrepareOptions options;
    options.cubic_tolerance = 1e-4 * size / kDefaultTextureSize;
    g.shape = prepare_shape(transform_shape(outline.shape, g.fit), options);
    g.outline = std::move(outline);
    return g;
}

PreparedGlyph prepare_glyph(const FontFace& font, char32_t codepoint, int size, double margin) {
    return prepare_glyph(font.load_char(codepoint), size, margin);
}

} // namespace noc

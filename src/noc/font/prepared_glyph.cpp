#include "noc/font/prepared_glyph.hpp"

#include "noc/runtime/errors.hpp"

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
    return prepare_glyph_index(font, font.glyph_index(codepoint), codepoint, size, margin);
}

PreparedGlyph prepare_glyph_index(const FontFace& font, std::uint32_t index, char32_t codepoint,
                                  int size, double margin) {
    GlyphOutline outline = font.load_glyph(index, codepoint);
    try {
        return prepare_glyph(std::move(outline), size, margin);
    } catch (const Error& e) {
        // Name the glyph: the geometry stage does not know where its shape came from.
        throw Error(e.kind(), font.path() + ": glyph " + std::to_string(index) +
                                  (codepoint ? " (" + codepoint_label(codepoint) + ")" : "") +
                                  ": " + e.what());
    }
}

} // namespace noc

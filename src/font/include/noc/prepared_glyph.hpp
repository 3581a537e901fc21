#pragma once
// One glyph ready for the SDF kernels: its outline, its glyph fit, and the prepared shape in
// texel units of the fit's S×S grid.
#include "noc/font_loader.hpp"
#include "noc/glyph_fit.hpp"
#include "noc/shape_preprocess.hpp"

namespace noc {

struct PreparedGlyph {
    GlyphOutline outline;
    GlyphFit fit;
    PreparedShape shape; // texel units
};

PreparedGlyph prepare_glyph(const FontFace& font, char32_t codepoint,
                            int size = kDefaultTextureSize, double margin = kDefaultMargin);
PreparedGlyph prepare_glyph(GlyphOutline outline, int size = kDefaultTextureSize,
                            double margin = kDefaultMargin);

} // namespace noc

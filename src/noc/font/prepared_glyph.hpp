#pragma once
// One glyph ready for the SDF kernels: its outline, its glyph fit, and the prepared shape in
// texel units of the fit's S×S grid.
#include "noc/export/noc_font_export.h"
#include "noc/font/font_face.hpp"
#include "noc/geometry/glyph_fit.hpp"
#include "noc/geometry/shape_preprocess.hpp"

namespace noc {

struct NOC_FONT_EXPORT PreparedGlyph {
    GlyphOutline outline;
    GlyphFit fit;
    PreparedShape shape; // texel units
};

NOC_FONT_EXPORT PreparedGlyph prepare_glyph(const FontFace& font, char32_t codepoint,
                                            int size = kDefaultTextureSize,
                                            double margin = kDefaultMargin);
// A glyph by index; `codepoint` (0 for none) is recorded with it.
NOC_FONT_EXPORT PreparedGlyph prepare_glyph_index(const FontFace& font, std::uint32_t glyph_index,
                                                  char32_t codepoint = 0,
                                                  int size = kDefaultTextureSize,
                                                  double margin = kDefaultMargin);
NOC_FONT_EXPORT PreparedGlyph prepare_glyph(GlyphOutline outline, int size = kDefaultTextureSize,
                                            double margin = kDefaultMargin);

} // namespace noc

#pragma once
// The glyph fit (docs/design.md, "Glyph space"): the outline's exact bounding box is centred in the
// S×S texel square and scaled uniformly so that its larger side spans S - 2m texels. Texel
// coordinates have y up, like font units; texel (i, j) has its centre at (i + 0.5, j + 0.5).
#include "noc/export/noc_base_export.h"
#include "noc/geometry/shape.hpp"

namespace noc {

constexpr int kDefaultTextureSize = 64;
constexpr double kDefaultMargin = 4.0; // texels

struct NOC_BASE_EXPORT GlyphFit {
    int size = kDefaultTextureSize;
    double margin = kDefaultMargin;
    double scale = 1.0; // texels per font unit
    Vec2 offset;        // texel = scale * font + offset
    Vec2 to_texel(Vec2 font) const {
        return {scale * font.x + offset.x, scale * font.y + offset.y};
    }
    Vec2 to_font(Vec2 texel) const {
        return {(texel.x - offset.x) / scale, (texel.y - offset.y) / scale};
    }
};

// Throws InvalidArgument for size < 1 or a margin that leaves no room. An invalid (empty)
// box gives the identity-like fit with scale 1 and the origin at the square's centre.
NOC_BASE_EXPORT GlyphFit fit_glyph(const Bounds& bounds, int size = kDefaultTextureSize,
                                   double margin = kDefaultMargin);

NOC_BASE_EXPORT Shape transform_shape(const Shape& shape, const GlyphFit& fit);

} // namespace noc

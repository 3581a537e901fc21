#include "noc/geometry/glyph_fit.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <string>

namespace noc {

namespace {

void check(int size, double margin) {
    if (size < 1 || size > 16384)
        throw Error(ErrorKind::InvalidArgument,
                    "texture size " + std::to_string(size) + " is outside 1..16384");
    if (!(margin >= 0) || 2 * margin >= size)
        throw Error(ErrorKind::InvalidArgument, "margin " + std::to_string(margin) +
                                                    " leaves no room in a texture of size " +
                                                    std::to_string(size));
}

GlyphFit centred(const Bounds& b, double scale, int size, double margin) {
    GlyphFit f;
    f.size = size;
    f.margin = margin;
    f.scale = scale;
    Vec2 c = b.valid ? Vec2{0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1)} : Vec2{0, 0};
    f.offset = {0.5 * size - scale * c.x, 0.5 * size - scale * c.y};
    return f;
}

} // namespace

GlyphFit fit_glyph(const Bounds& b, int size, double margin) {
    check(size, margin);
    double extent = b.valid ? std::max(b.width(), b.height()) : 0.0;
    double scale = extent > 0 ? (size - 2 * margin) / extent : 1.0;
    return centred(b, scale, size, margin);
}

Shape transform_shape(const Shape& shape, const GlyphFit& fit) {
    Shape out = shape;
    for (Contour& c : out.contours)
        for (Segment& s : c.segments)
            for (int i = 0; i <= s.degree(); ++i)
                s.p[i] = fit.to_texel(s.p[i]);
    return out;
}

} // namespace noc

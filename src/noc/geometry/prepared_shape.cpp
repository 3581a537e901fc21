#include "noc/geometry/prepared_shape.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

std::size_t PreparedShape::visible_count() const {
    return static_cast<std::size_t>(std::count_if(
        segments.begin(), segments.end(), [](const PreparedSegment& s) { return s.visible; }));
}

Vec2 prepared_point(const PreparedSegment& s, double t) {
    double u = 1 - t;
    return (u * u) * s.p0 + (2 * u * t) * s.p1 + (t * t) * s.p2;
}

double PreparedShape::visible_length() const {
    double len = 0;
    for (const PreparedSegment& s : segments) {
        if (!s.visible) continue;
        if (!s.quadratic) {
            Vec2 d = s.p2 - s.p0;
            len += std::sqrt(dot(d, d));
            continue;
        }
        // A 16-step polyline: within 0.1 % of a quadratic's length at glyph curvatures.
        Vec2 prev = s.p0;
        for (int i = 1; i <= 16; ++i) {
            double t = i / 16.0;
            Vec2 q = (1 - t) * (1 - t) * s.p0 + 2 * (1 - t) * t * s.p1 + t * t * s.p2;
            Vec2 d = q - prev;
            len += std::sqrt(dot(d, d));
            prev = q;
        }
    }
    return len;
}

} // namespace noc

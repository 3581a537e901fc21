#include "noc/geometry/prepared_shape.hpp"

#include <algorithm>

namespace noc {

std::size_t PreparedShape::visible_count() const {
    return static_cast<std::size_t>(std::count_if(
        segments.begin(), segments.end(), [](const PreparedSegment& s) { return s.visible; }));
}

Vec2 prepared_point(const PreparedSegment& s, double t) {
    double u = 1 - t;
    return (u * u) * s.p0 + (2 * u * t) * s.p1 + (t * t) * s.p2;
}

} // namespace noc

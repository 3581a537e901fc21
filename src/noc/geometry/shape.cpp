#include "noc/geometry/shape.hpp"

#include "noc/geometry/segment_math.hpp"

#include <algorithm>

namespace noc {

bool Shape::empty() const {
    return segment_count() == 0;
}

std::size_t Shape::segment_count() const {
    std::size_t n = 0;
    for (const Contour& c : contours)
        n += c.segments.size();
    return n;
}

void Bounds::add(Vec2 p) {
    if (!valid) {
        x0 = x1 = p.x;
        y0 = y1 = p.y;
        valid = true;
        return;
    }
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
}

Bounds exact_bounds(const Shape& shape) {
    Bounds b;
    for (const Contour& c : shape.contours)
        for (const Segment& s : c.segments)
            add_segment_bounds(s, b);
    return b;
}

void add_polygon(Shape& shape, const std::vector<Vec2>& points) {
    Contour c;
    for (std::size_t i = 0; i < points.size(); ++i)
        c.segments.push_back(make_line(points[i], points[(i + 1) % points.size()]));
    shape.contours.push_back(std::move(c));
}

} // namespace noc

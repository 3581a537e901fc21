#pragma once
// A glyph outline as closed contours of line, quadratic and cubic Bézier segments, in font
// units with y up. Independent of FreeType so that tests can build shapes by hand.
#include "noc/export/noc_base_export.h"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_BASE_EXPORT Vec2 {
    double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) {
    return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
    return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a) {
    return {s * a.x, s * a.y};
}
inline double dot(Vec2 a, Vec2 b) {
    return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b) {
    return a.x * b.y - a.y * b.x;
}

enum class SegmentKind : std::uint8_t { Line = 1, Quadratic = 2, Cubic = 3 };

// p[0] is the start point and p[degree] the end point; unused points are ignored.
struct NOC_BASE_EXPORT Segment {
    SegmentKind kind = SegmentKind::Line;
    Vec2 p[4];
    int degree() const { return static_cast<int>(kind); }
    Vec2 start() const { return p[0]; }
    Vec2 end() const { return p[degree()]; }
};

inline Segment make_line(Vec2 a, Vec2 b) {
    return {SegmentKind::Line, {a, b, {}, {}}};
}
inline Segment make_quadratic(Vec2 a, Vec2 c, Vec2 b) {
    return {SegmentKind::Quadratic, {a, c, b, {}}};
}
inline Segment make_cubic(Vec2 a, Vec2 c1, Vec2 c2, Vec2 b) {
    return {SegmentKind::Cubic, {a, c1, c2, b}};
}

struct NOC_BASE_EXPORT Contour {
    std::vector<Segment> segments; // closed: the last segment ends where the first starts
};

enum class FillRule : std::uint8_t { NonZero = 0, EvenOdd = 1 };

struct NOC_BASE_EXPORT Shape {
    std::vector<Contour> contours;
    FillRule fill_rule = FillRule::NonZero;
    bool empty() const;
    std::size_t segment_count() const;
};

struct NOC_BASE_EXPORT Bounds {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool valid = false; // false for a shape with no segments
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
    void add(Vec2 p);
};

// The exact bounding box of the curves (not of their control points).
NOC_BASE_EXPORT Bounds exact_bounds(const Shape& shape);

// Adds a closed polygon (for tests and synthetic shapes).
NOC_BASE_EXPORT void add_polygon(Shape& shape, const std::vector<Vec2>& points);

} // namespace noc

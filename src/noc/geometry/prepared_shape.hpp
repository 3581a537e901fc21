#pragma once
// What the SDF stage consumes: a shape as lines and quadratics only, each monotone in y (a
// horizontal ray crosses each at most once), split wherever two pieces cross, each flagged
// `visible` when it lies on the boundary of the filled region (shape_preprocess.hpp makes them).
#include "noc/export/noc_base_export.h"
#include "noc/geometry/shape.hpp"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_BASE_EXPORT PreparedSegment {
    Vec2 p0, p1, p2;        // a line has p1 = (p0 + p2) / 2
    bool quadratic = false; // false: a line from p0 to p2
    bool visible = true;    // on the boundary of the filled region
    // The segment of the source Shape it was cut from (its index counting every contour's
    // segments in order), and whether the filled region lies on its left (looking from p0
    // towards p2, y up): what a multi-channel field needs (atlas/msdf_fields.hpp).
    std::uint32_t source = 0;
    bool fill_left = false;
};

struct NOC_BASE_EXPORT PreparedShape {
    std::vector<PreparedSegment> segments;
    FillRule fill_rule = FillRule::NonZero;
    bool empty() const { return segments.empty(); }
    std::size_t visible_count() const;
    // Length of the visible outline (the filled region's boundary), in shape units.
    double visible_length() const;
};

// A point of a prepared segment at parameter t.
NOC_BASE_EXPORT Vec2 prepared_point(const PreparedSegment& s, double t);

} // namespace noc

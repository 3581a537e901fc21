#pragma once
// Turns a Shape into what the SDF kernels consume: lines and quadratics only, each monotone
// in y (so a horizontal ray crosses each at most once), split wherever two segments cross,
// and each piece flagged `visible` when it lies on the boundary of the filled region. The
// distance is measured to visible pieces only, so overlapping contours leave no seam; the
// winding number is taken over all pieces, which still form the original closed contours.
#include "noc/shape.hpp"

#include <vector>

namespace noc {

struct PreparedSegment {
    Vec2 p0, p1, p2;        // a line has p1 = (p0 + p2) / 2
    bool quadratic = false; // false: a line from p0 to p2
    bool visible = true;    // on the boundary of the filled region
};

struct PreparedShape {
    std::vector<PreparedSegment> segments;
    FillRule fill = FillRule::NonZero;
    bool empty() const { return segments.empty(); }
    std::size_t visible_count() const;
};

struct PrepareOptions {
    // Largest distance between a cubic and the quadratics that replace it, in shape units.
    // The default suits shapes in texels of a 64×64 grid (1e-4 texel ≈ 1.6e-6 em at the
    // default fit); pass a tolerance in the units of the shape you prepare.
    double cubic_tolerance = 1e-4;
};

PreparedShape prepare_shape(const Shape& shape, const PrepareOptions& options = {});

// Evaluates a prepared segment (for tests and samplers).
Vec2 prepared_point(const PreparedSegment& s, double t);

} // namespace noc

#pragma once
// Evaluation, splitting and bounds of single Bézier segments, and the conversion of cubics
// to quadratics within a bounded distance.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/shape.hpp"

#include <vector>

namespace noc {

NOC_BASE_EXPORT Vec2 segment_point(const Segment& s, double t);
NOC_BASE_EXPORT Vec2 segment_derivative(const Segment& s, double t);
// The piece of `s` for parameters [t0, t1], as a segment of the same degree.
NOC_BASE_EXPORT Segment segment_subrange(const Segment& s, double t0, double t1);
// Adds the extreme points of the curve (endpoints and interior extrema) to `b`.
NOC_BASE_EXPORT void add_segment_bounds(const Segment& s, Bounds& b);

// Approximates a cubic by quadratics whose distance from it is at most `tolerance` (same
// units as the points). Uses the standard bound on the difference between a cubic and its
// mid-point quadratic, sqrt(3)/36 * |p3 - 3 p2 + 3 p1 - p0|, subdividing uniformly until it
// holds. Lines and quadratics are returned unchanged.
NOC_BASE_EXPORT std::vector<Segment> cubic_to_quadratics(const Segment& cubic, double tolerance);
NOC_BASE_EXPORT double cubic_to_quadratic_error_bound(const Segment& cubic);

} // namespace noc

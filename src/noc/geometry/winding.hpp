#pragma once
// Inside or outside: horizontal-ray crossings and winding numbers of prepared shapes, with the
// half-open rule in y ([low, high)) so that a vertex shared by two pieces counts once. Shape
// preprocessing classifies pieces with it; the SDF and coverage references take signs from it.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/prepared_shape.hpp"

namespace noc {

// Where the horizontal line at height y crosses a y-monotone piece: x and the direction
// (+1 upwards). False when it does not cross.
NOC_BASE_EXPORT bool ray_crossing(const PreparedSegment& s, double y, double& x, int& dir);

// Winding number of the closed pieces around p (a ray towards +x).
NOC_BASE_EXPORT int winding_number(const PreparedShape& shape, Vec2 p);
NOC_BASE_EXPORT bool is_filled(const PreparedShape& shape, Vec2 p);
NOC_BASE_EXPORT bool is_filled(int winding, FillRule rule);

} // namespace noc

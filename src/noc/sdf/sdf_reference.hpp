#pragma once
// The plain C++ double-precision twin of kernels/sdf/sdf.cl: the exact signed distance from a
// prepared shape (texel units, positive inside), its normalisation and the valid-region mask.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/prepared_shape.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// Distance from p to one segment.
NOC_BASE_EXPORT double segment_distance(const PreparedSegment& s, Vec2 p);
// The same and the parameter of the closest point (the kernel's noc_closest_line/_quad).
struct NOC_BASE_EXPORT SegmentClosest {
    double distance = 0, t = 0;
};
NOC_BASE_EXPORT SegmentClosest segment_closest(const PreparedSegment& s, Vec2 p);
// Distance from p to the boundary of the filled region (the visible pieces); +inf if none.
NOC_BASE_EXPORT double boundary_distance(const PreparedShape& shape, Vec2 p);
// Positive inside. An empty shape gives -inf everywhere.
NOC_BASE_EXPORT double signed_distance(const PreparedShape& shape, Vec2 p);

struct NOC_BASE_EXPORT SdfGrid {
    int size = 0;
    std::vector<float> d;           // size×size, top row first
    std::vector<float> sdf;         // normalised
    std::vector<std::uint8_t> mask; // MaskState values
};

NOC_BASE_EXPORT SdfGrid reference_sdf_grid(const PreparedShape& shape, int size, double spread);

} // namespace noc

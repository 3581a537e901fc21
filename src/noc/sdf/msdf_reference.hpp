#pragma once
// The plain C++ double-precision twin of kernels/sdf/msdf.cl: msdfgen's multi-channel signed
// pseudo-distance of a prepared shape whose segments carry edge colours
// (geometry/edge_colouring.hpp), and the channel word the kernel reads per segment.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/prepared_shape.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace noc {

// The kernel's per-segment word (NOC_EDGE_* of kernel_contract.h): the colour of the source
// edge each segment was cut from (edge_colour[segment.source]) and its filled side. Throws
// InvalidArgument when a source lies past edge_colour.
NOC_BASE_EXPORT std::vector<std::uint32_t>
segment_channels(const PreparedShape& shape, const std::vector<std::uint8_t>& edge_colour);

// (r, g, b, true signed distance) at p, shape units, positive inside; channels from
// segment_channels.
NOC_BASE_EXPORT std::array<double, 4>
msdf_reference(const PreparedShape& shape, const std::vector<std::uint32_t>& channels, Vec2 p);

// The median of three: what a shader reconstructs the distance from.
inline double median3(double a, double b, double c) {
    return a < b ? (b < c ? b : (a < c ? c : a)) : (a < c ? a : (b < c ? c : b));
}

} // namespace noc

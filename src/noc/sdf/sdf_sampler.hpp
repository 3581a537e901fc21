#pragma once
// Host side of kernels/sdf/sdf.cl: uploads many prepared shapes as one flat segment buffer with
// per-glyph offsets, and samples exact signed distances for all of them in one launch.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/launch.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// Shapes resident on the device: segments of glyph g are [offsets[g], offsets[g + 1]).
struct NOC_CORE_EXPORT DeviceShapes {
    cl::Buffer segments;   // NOC_SEGMENT_FLOATS floats per segment
    cl::Buffer offsets;    // uint, glyphs + 1
    cl::Buffer fill_rules; // uint per glyph: 0 nonzero, 1 even-odd
    std::uint32_t glyphs = 0;
    std::uint32_t segment_count = 0;
};

struct NOC_CORE_EXPORT SdfSamples {
    std::vector<float> d;           // texels, positive inside
    std::vector<float> sdf;         // normalised
    std::vector<std::uint8_t> mask; // MaskState values
};

class NOC_CORE_EXPORT SdfSampler {
  public:
    explicit SdfSampler(Runtime& runtime);

    DeviceShapes upload(const std::vector<const PreparedShape*>& shapes);

    // One launch over all points; point i is measured against glyph glyph_of_point[i].
    SdfSamples sample_points(const DeviceShapes& shapes, const std::vector<Vec2>& points,
                             const std::vector<std::uint32_t>& glyph_of_point,
                             double spread = kDefaultSpread);

    // The size×size texel centres of every glyph in one launch; grids are top row first.
    std::vector<SdfGrid> sample_grids(const DeviceShapes& shapes, int size,
                                      double spread = kDefaultSpread);

  private:
    Runtime* runtime_;
    std::size_t local_;
    Kernel points_kernel_;
    Kernel grid_kernel_;
};

// The flat layout the kernel reads (NOC_SEGMENT_FLOATS per segment), for tests and packing.
NOC_CORE_EXPORT std::vector<float> pack_segments(const PreparedShape& shape);

} // namespace noc

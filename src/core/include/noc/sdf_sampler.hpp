#pragma once
// Host side of kernels/sdf.cl: uploads many prepared shapes as one flat segment buffer with
// per-glyph offsets, and samples exact signed distances for all of them in one launch.
#include "noc/cl_runtime.hpp"
#include "noc/sdf_reference.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// Shapes resident on the device: segments of glyph g are [offset[g], offset[g + 1]).
struct DeviceShapes {
    cl::Buffer segments; // float8 per segment
    cl::Buffer offsets;  // uint, glyphs + 1
    cl::Buffer fill;     // uint per glyph
    std::uint32_t glyphs = 0;
    std::uint32_t segment_count = 0;
};

struct SdfSamples {
    std::vector<float> d;           // texels, positive inside
    std::vector<float> sdf;         // normalised
    std::vector<std::uint8_t> mask; // MaskState values
};

class SdfSampler {
  public:
    explicit SdfSampler(Runtime& runtime);

    DeviceShapes upload(const std::vector<const PreparedShape*>& shapes);

    // One launch over all points; point i is measured against glyph glyph_of_point[i].
    SdfSamples sample_points(const DeviceShapes& shapes, const std::vector<Vec2>& points,
                             const std::vector<std::uint32_t>& glyph_of_point, double spread = 4.0);

    // The size×size texel centres of every glyph in one launch; grids are top row first.
    std::vector<SdfGrid> sample_grids(const DeviceShapes& shapes, int size, double spread = 4.0);

  private:
    Runtime* runtime_;
    cl::Kernel points_kernel_;
    cl::Kernel grid_kernel_;
};

// The flat float8 layout the kernel reads (8 floats per segment), for tests and packing.
std::vector<float> pack_segments(const PreparedShape& shape);

} // namespace noc

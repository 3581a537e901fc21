#pragma once
// Host side of kernels/sdf/msdf.cl: prepared shapes with edge colours uploaded as the SDF
// kernel's segment buffers plus one channel word per segment (msdf_reference.hpp), and the
// multi-channel signed pseudo-distance of many points of many glyphs in one launch.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/launch.hpp"
#include "noc/sdf/msdf_reference.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT DeviceColouredShapes {
    DeviceShapes shapes;
    cl::Buffer channels; // uint per segment
};

class NOC_CORE_EXPORT MsdfSampler {
  public:
    explicit MsdfSampler(Runtime& runtime);

    // channels[g]: segment_channels of shapes[g].
    DeviceColouredShapes upload(const std::vector<const PreparedShape*>& shapes,
                                const std::vector<std::vector<std::uint32_t>>& channels);

    // (r, g, b, true signed distance) per point, shape units, positive inside.
    std::vector<std::array<float, 4>>
    sample_points(const DeviceColouredShapes& shapes, const std::vector<Vec2>& points,
                  const std::vector<std::uint32_t>& glyph_of_point);

  private:
    Runtime* runtime_;
    std::size_t local_;
    SdfSampler sdf_;
    Kernel kernel_;
};

} // namespace noc

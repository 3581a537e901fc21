#pragma once
// Where the time of one real-time frame went (render/rasterizer.hpp).
#include <cstdint>

namespace noc {

struct RasterTimings {
    double bin_s = 0;        // counting, prefix sum, scatter and per-tile depth sort
    double shade_s = 0;      // pixels
    double total_s = 0;      // wall time of the frame, launches to completion
    std::uint64_t pairs = 0; // (instance, tile) pairs binned
};

} // namespace noc

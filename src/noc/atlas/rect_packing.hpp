#pragma once
// Rectangle packing through Debian's stb_rect_pack.h (libstb-dev): the one place that includes it.
#include "noc/export/noc_atlas_export.h"

#include <vector>

namespace noc {

struct NOC_ATLAS_EXPORT PackRect {
    int w = 0, h = 0;
    int x = 0, y = 0; // where it went (top-left, y down)
    bool packed = false;
};

// Packs as many of `rects` as fit into a width×height bin (Skyline, bottom-left heuristic);
// true when all fit.
NOC_ATLAS_EXPORT bool pack_rects(std::vector<PackRect>& rects, int width, int height);

} // namespace noc

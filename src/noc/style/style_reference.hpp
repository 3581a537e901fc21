#pragma once
// The plain C++ twin of the generated style code (style_codegen.hpp): one instance's layers at
// one pixel, in double precision from the same numbers (style_math.hpp).
#include "noc/export/noc_base_export.h"
#include "noc/style/style_graph.hpp"

#include <functional>

namespace noc {

// One instance at one pixel, as the rasterizer's shading loop has it.
struct NOC_BASE_EXPORT StylePixel {
    double u = 0, v = 0;          // the texture point, [0, 1) (v down)
    double px = 0, py = 0;        // the pixel centre on screen
    double kpx = 1;               // on-screen pixels per texel
    double em_texels = 56;        // texels per em of the instance's glyph
    double fill_opacity = 0;      // the plain path's opacity of the glyph's fill at (u, v)
    const float* color = nullptr; // the instance's colour, straight RGBA
    int size = 64;                // texture side S
    double threshold = 0.5, spread = 4;
    double margin = 4; // the texture's empty border, texels (how far shadows move)
    std::function<double(double u, double v)> sdf; // the SDF at a texture point
};

// The instance's layers composited: premultiplied RGBA into acc.
NOC_BASE_EXPORT void style_reference(const StyleGraph& graph, const StylePixel& p, double acc[4]);

} // namespace noc

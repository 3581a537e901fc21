#pragma once
// The plain C++ twin of the rasterizer's backward pass (rasterizer_backward.hpp): a smooth L1
// loss between a scene's composited frame and a target frame, and its gradient with respect to
// every texel of the scene's textures — through the premultiplied "over" of each pixel's
// instances and their effect layers, the opacity clamps and the bilinear samples. Double
// precision, scattered from each pixel to the texels it samples.
#include "noc/export/noc_base_export.h"
#include "noc/render/scene.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <vector>

namespace noc {

struct NOC_BASE_EXPORT SceneLossGradient {
    double loss = 0;
    std::vector<std::vector<double>> texels; // per scene texture, size² values, top row first
};

// loss = scale · Σ over pixels and RGBA channels of smoothL1_beta(c − target), c the frame of
// render_scene_composite_reference (premultiplied RGBA), target 4 floats a pixel, top row first.
NOC_BASE_EXPORT SceneLossGradient scene_loss_backward_reference(
    const Scene& scene, const std::vector<std::vector<float>>& textures, int size,
    const std::vector<float>& target, double beta, double scale, float threshold = 0.5f,
    float spread = static_cast<float>(kDefaultSpread));

} // namespace noc

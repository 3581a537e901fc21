#pragma once
// The plain C++ twin of the real-time renderer (rasterizer.hpp): every pixel composites the
// instances covering it, far to near, with the effects of the scene, in double precision.
#include "noc/export/noc_base_export.h"
#include "noc/render/scene.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// textures[t] is scene texture t (size×size, top row first). RGBA8 packed like read_frame().
NOC_BASE_EXPORT std::vector<std::uint32_t> NOC_BASE_EXPORT render_scene_reference(
    const Scene& scene, const std::vector<std::vector<float>>& textures, int size,
    float threshold = 0.5f, float spread = static_cast<float>(kDefaultSpread));

// The same before rounding: premultiplied RGBA, 4 doubles a pixel, top row first.
NOC_BASE_EXPORT std::vector<double> render_scene_composite_reference(
    const Scene& scene, const std::vector<std::vector<float>>& textures, int size,
    float threshold = 0.5f, float spread = static_cast<float>(kDefaultSpread));

// The parts both the forward and the backward twins use. Instances in compositing order: far
// first (larger depth), then by index.
NOC_BASE_EXPORT std::vector<std::uint32_t> scene_draw_order(const Scene& scene);

// One instance at one pixel: the layers the scene's style draws, back to front (shadow, glow,
// outline, fill), each with its colour, opacity, and the opacity's derivatives with respect to
// the SDF sampled at the pixel's point (d_main) and at the shadow's point (d_shadow); zero where
// a clamp saturates.
struct NOC_BASE_EXPORT InstanceLayers {
    int count = 0;
    const float* color[4] = {};
    double opacity[4] = {}, d_main[4] = {}, d_shadow[4] = {};
    double u = 0, v = 0, shadow_u = 0, shadow_v = 0; // sample points, texture units [0, 1)
};
// False when pixel centre (px, py) lies outside the instance's texture square.
NOC_BASE_EXPORT bool instance_layers_reference(const GlyphInstance& g, const EffectStyle& style,
                                               const std::vector<float>& texture, int size,
                                               float threshold, float spread, double px, double py,
                                               InstanceLayers& out);
// One instance at one pixel drawn with a style graph (style/style_reference.hpp): false outside
// its texture square, else its premultiplied RGBA in acc.
NOC_BASE_EXPORT bool styled_instance_reference(const GlyphInstance& g, const StyleGraph& style,
                                               const std::vector<float>& texture, int size,
                                               float threshold, float spread, double margin,
                                               double px, double py, double acc[4]);
// The layers composited "over" each other: premultiplied RGBA.
NOC_BASE_EXPORT void composite_layers(const InstanceLayers& layers, double acc[4]);

} // namespace noc

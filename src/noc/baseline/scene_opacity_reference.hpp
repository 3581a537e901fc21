#pragma once
// The plain C++ twin of the baselines' real-time scene kernels (kernels/baseline/*_scene.cl):
// every pixel composites the instances covering it far to near, premultiplied "over", as the
// NOC's rasterizer does without effects, with the opacity a baseline gives at the pixel's point
// of the instance's texture square. RGBA8 packed like Rasterizer::read_frame().
#include "noc/export/noc_base_export.h"
#include "noc/render/scene.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace noc {

// The opacity of scene texture `texture` at (u, v) of its square (u right, v down, both in
// [0, 1), as a texture's rows run top first), drawn at kpx on-screen pixels per texel of a
// size×size texture.
using InstanceOpacity =
    std::function<double(std::uint32_t texture, double u, double v, double kpx)>;

NOC_BASE_EXPORT std::vector<std::uint32_t>
render_scene_opacity_reference(const Scene& scene, int size, const InstanceOpacity& opacity);

} // namespace noc

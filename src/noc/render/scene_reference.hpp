#pragma once
// The plain C++ twin of the real-time renderer (rasterizer.hpp): every pixel composites the
// instances covering it, far to near, with the effects of the scene, in double precision.
#include "noc/render/scene.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// textures[t] is scene texture t (size×size, top row first). RGBA8 packed like read_frame().
std::vector<std::uint32_t>
render_scene_reference(const Scene& scene, const std::vector<std::vector<float>>& textures,
                       int size, float threshold = 0.5f,
                       float spread = static_cast<float>(kDefaultSpread));

} // namespace noc

#pragma once
// The NeRF-MLP baseline in the real-time scene (the paper's Table 2): the NOC's rasterizer bins
// and depth-sorts the instances, then kernels/baseline/nerf_scene.cl runs each instance's network
// at every pixel it covers, every frame (the baseline has no texture to cache). Twin:
// render_scene_opacity_reference with nerf_scene_opacity_reference.
#include "noc/baseline/nerf_config.hpp"
#include "noc/export/noc_core_export.h"
#include "noc/render/raster_timings.hpp"
#include "noc/render/scene.hpp"
#include "noc/runtime/runtime.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace noc {

class NOC_CORE_EXPORT NerfSceneRenderer {
  public:
    // Uploads the models; throws InvalidArgument when they do not fit their configuration.
    NerfSceneRenderer(Runtime& runtime, const NerfModels& models);
    ~NerfSceneRenderer();
    NerfSceneRenderer(const NerfSceneRenderer&) = delete;
    NerfSceneRenderer& operator=(const NerfSceneRenderer&) = delete;

    // Instance textures index the models; throws InvalidArgument naming an instance out of range.
    void set_scene(const Scene& scene);
    // One frame: bin_s the rasterizer's binning, shade_s the networks and compositing.
    RasterTimings render(float threshold = 0.5f, float spread = static_cast<float>(kDefaultSpread));
    // The last frame, RGBA8 packed like Rasterizer::read_frame().
    std::vector<std::uint32_t> read_frame();

  private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace noc

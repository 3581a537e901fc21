#include "noc/baseline/nerf_scene.hpp"

#include "noc/render/rasterizer.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/launch_params.hpp"

#include <chrono>

namespace noc {

struct NerfSceneRenderer::State {
    Runtime* rt;
    NerfModels models;
    Rasterizer raster; // binning only
    Kernel shade;
    cl::Buffer params, masks, frame;
    bool has_scene = false; // the frame's size and background are the rasterizer's bins'

    State(Runtime& r, const NerfModels& m)
        : rt(&r), models(m),
          raster(r, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Pixel) {}
};

NerfSceneRenderer::NerfSceneRenderer(Runtime& rt, const NerfModels& models)
    : state_(std::make_unique<State>(rt, models)) {
    const NerfConfig& c = models.config;
    const std::size_t S = static_cast<std::size_t>(models.size);
    if (models.glyphs == 0 ||
        models.params.size() != std::size_t(models.glyphs) * c.total_params() ||
        models.masks.size() != std::size_t(models.glyphs) * S * S)
        throw Error(ErrorKind::InvalidArgument,
                    "NeRF-MLP scene: the models do not fit their configuration and masks");
    cl::Program prog = build_program(rt,
                                     {"model/vector_sum.cl", "render/render_path.cl",
                                      "baseline/nerf.cl", "baseline/nerf_scene.cl"},
                                     c.to_defines());
    state_->shade = Kernel(rt, prog, "nerf_scene_shade");
    state_->params = upload(rt, models.params, "the NeRF-MLP parameters");
    state_->masks = upload(rt, models.masks, "the NeRF-MLP masks");
}

NerfSceneRenderer::~NerfSceneRenderer() = default;

void NerfSceneRenderer::set_scene(const Scene& scene) {
    State& s = *state_;
    // Each instance's slot word is its glyph: page 0, slot = the model.
    std::vector<PoolSlot> slots(s.models.glyphs);
    for (std::uint32_t g = 0; g < s.models.glyphs; ++g)
        slots[g] = PoolSlot{0, g};
    s.raster.set_scene(scene, slots); // validates the instances, names one out of range
    s.frame = device_buffer(*s.rt, std::size_t(scene.width) * scene.height * 4, "the frame",
                            Access::WriteOnly);
    s.has_scene = true;
}

RasterTimings NerfSceneRenderer::render(float threshold, float spread) {
    State& s = *state_;
    if (!s.has_scene) throw Error(ErrorKind::InvalidArgument, "NeRF-MLP scene: no scene set");
    const LaunchParams& lp = launch_params(s.rt->info());
    RasterTimings t;
    auto t0 = std::chrono::steady_clock::now();
    t.bin_s = s.raster.bin();
    RasterBins b = s.raster.bins();
    const NocRasterFrame fr =
        raster_frame(b, static_cast<cl_uint>(s.models.size), threshold, spread);
    // Small work-groups, as the BFI's: each work-item holds a tile of the network's activations.
    const LaunchShape sh = s.shade.shape(
        cl::NDRange((std::size_t(b.width) + NOC_TILE - 1) / NOC_TILE, std::size_t(b.height)),
        cl::NDRange(lp.tile_mlp_local, 1));
    cl::Event ev = s.shade.launch(sh.global, sh.local, b.list, b.tile_offsets, b.geo0, b.geo1,
                                  b.color, b.slot, s.params, s.masks, fr, s.frame);
    t.shade_s = event_seconds(ev);
    t.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return t;
}

std::vector<std::uint32_t> NerfSceneRenderer::read_frame() {
    State& s = *state_;
    if (!s.has_scene) return {};
    const RasterBins b = s.raster.bins();
    std::vector<std::uint32_t> out(std::size_t(b.width) * b.height);
    if (!out.empty()) download_bytes(*s.rt, s.frame, 0, out.size() * 4, out.data(), "the frame");
    return out;
}

} // namespace noc

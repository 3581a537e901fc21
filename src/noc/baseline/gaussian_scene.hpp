#pragma once
// The Gaussian-splatting baseline in the real-time scene (the paper's Table 2, 3DGS row): the
// scene the NOC's rasterizer draws (render/scene.hpp), its instances binned by that rasterizer
// and shaded by splatting every instance's Gaussians at every pixel it covers, every frame
// (kernels/baseline/gaussian_scene.cl; twin: render_scene_opacity_reference with
// ref_gaussian_opacity_at). The OpenCL objects stay in the source file.
#include "noc/baseline/gaussian_render.hpp"
#include "noc/export/noc_core_export.h"
#include "noc/render/raster_timings.hpp"
#include "noc/render/scene.hpp"
#include "noc/runtime/runtime.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace noc {

// Cells per side of the per-glyph splat grid: 32 (2-texel cells at the 64-texel square, about
// a trained splat's 3-sigma radius). Finer cells list fewer splats that miss a cell's points
// (PoCL, 62 random 2,569-splat glyphs, 5,000 instances: 8 cells 3.0 s a frame, 16 2.3 s, 32
// 1.8 s) for memory only: glyphs × cells² offsets and the entries.
constexpr int kGaussianSceneCells = 32;
constexpr int kMaxGaussianSceneCells = 256;

class NOC_CORE_EXPORT GaussianSceneRenderer {
  public:
    // Validates the models, uploads them and bins each glyph's splats into a cells × cells grid
    // over its square (once; cells in [1, kMaxGaussianSceneCells]). Throws InvalidArgument.
    GaussianSceneRenderer(Runtime& runtime, const GaussianModels& models,
                          int cells = kGaussianSceneCells);
    ~GaussianSceneRenderer();
    GaussianSceneRenderer(const GaussianSceneRenderer&) = delete;
    GaussianSceneRenderer& operator=(const GaussianSceneRenderer&) = delete;

    // instance.texture indexes the models' glyphs; throws InvalidArgument naming the first
    // instance out of range (and for scenes with effects, which this baseline does not draw).
    void set_scene(const Scene& scene);
    // One frame: bin_s = the rasterizer's instance binning, shade_s = splatting (device
    // seconds), total_s = wall time to completion, pairs = (instance, tile) pairs binned.
    RasterTimings render();
    // The last frame, RGBA8 packed little-endian (R in the low byte), top row first, as
    // Rasterizer::read_frame(). Throws InvalidArgument before the first render().
    std::vector<std::uint32_t> read_frame();

    // Splat entries of every glyph's cell lists (a splat counts once per cell it touches).
    std::uint64_t cell_entries() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace noc

#pragma once
// The real-time renderer (docs/design.md, "Real-time renderer"; kernels/render/rasterizer.cl):
// a tiled compute rasterizer that bins instances into NOC_RASTER_TILE² screen tiles (per-tile
// counts and a prefix sum on the device), orders each tile's list by depth, and shades every
// pixel by compositing its tile's instances far to near, premultiplied "over", sampling the
// texture pool through its backend, into an RGBA8 frame (an image2d or a packed buffer, per
// runtime/launch_params.hpp). Twin: scene_reference.hpp.
#include "noc/export/noc_core_export.h"
#include "noc/inference/texture_pool.hpp"
#include "noc/render/raster_timings.hpp"
#include "noc/render/scene.hpp"
#include "noc/runtime/kernel_contract.h"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/launch_params.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

enum class FrameBackend { Image, Buffer };
NOC_CORE_EXPORT FrameBackend default_frame_backend(const DeviceInfo& device);

// The shading kernel's shape: a work-item per pixel (GPUs), or per NOC_SPAN-pixel span with
// explicit float16 vectors (CPU devices; needs the buffer pool and the buffer frame).
enum class ShadeShape { Pixel, Span };
NOC_CORE_EXPORT ShadeShape default_shade_shape(const DeviceInfo& device, PoolBackend pool,
                                               FrameBackend frame);

constexpr int kRasterTile = NOC_RASTER_TILE;
// Texture pool pages one frame samples (the shading kernel's page arguments).
constexpr std::uint32_t kFramePages = NOC_FRAME_PAGES;

// A binned scene on the device, as the shading kernels read it (set_scene() and bin() made it;
// valid while the rasterizer keeps that scene). Edit feedback's backward pass reads the same.
struct NOC_CORE_EXPORT RasterBins {
    const cl::Buffer &list, &tile_offsets, &geo0, &geo1, &color, &slot, &effects_params;
    std::uint32_t tiles_x = 0, instances = 0;
    int width = 0, height = 0;
    bool effects = false;
    float background[4] = {0, 0, 0, 1}; // straight RGBA
};

// A straight RGBA colour premultiplied, as the shading kernels take the background.
inline cl_float4 premultiplied(const float rgba[4]) {
    const float a = rgba[3];
    return {{rgba[0] * a, rgba[1] * a, rgba[2] * a, a}};
}

// One frame's scalars as the shading kernels over the tile lists take them (the contract's
// NocRasterFrame), made here for every such launch: the background premultiplied, size texels
// on a texture's side, the SDF's threshold and spread; the kernel-specific fields 0.
inline NocRasterFrame raster_frame(const float background[4], std::uint32_t tiles_x, int width,
                                   int height, std::uint32_t size, float threshold, float spread) {
    NocRasterFrame f{};
    const cl_float4 bg = premultiplied(background);
    for (int c = 0; c < 4; ++c)
        f.background[c] = bg.s[c];
    f.tiles_x = tiles_x;
    f.width = static_cast<std::uint32_t>(width);
    f.height = static_cast<std::uint32_t>(height);
    f.size = size;
    f.threshold = threshold;
    f.spread = spread;
    return f;
}
inline NocRasterFrame raster_frame(const RasterBins& b, std::uint32_t size, float threshold,
                                   float spread) {
    return raster_frame(b.background, b.tiles_x, b.width, b.height, size, threshold, spread);
}

class NOC_CORE_EXPORT Rasterizer {
  public:
    Rasterizer(Runtime& runtime, PoolBackend pool_backend, FrameBackend frame_backend);
    Rasterizer(Runtime& runtime, PoolBackend pool_backend, FrameBackend frame_backend,
               ShadeShape shape);

    // Uploads the instances; texture_slots[t] is where scene texture t lives in the pool (on up
    // to NOC_FRAME_PAGES different pages). Sizes the binning buffers for this scene.
    void set_scene(const Scene& scene, const std::vector<PoolSlot>& texture_slots);
    // Renders one frame with the textures of `pool` (threshold t_o and spread r).
    RasterTimings render(const TexturePool& pool, float threshold = 0.5f,
                         float spread = static_cast<float>(kDefaultSpread));
    // Bins the scene into its tiles (render() does it first); the device seconds it took.
    double bin();
    RasterBins bins() const;
    // The program's build options (pool and frame backends).
    const std::string& build_options() const { return options_; }
    // The last frame, RGBA8 packed little-endian (R in the low byte), top row first.
    std::vector<std::uint32_t> read_frame();

  private:
    Runtime* runtime_;
    PoolBackend pool_backend_;
    FrameBackend frame_backend_;
    ShadeShape shape_;
    const LaunchParams* params_;
    Kernel count_, scan_, scatter_, sort_, shade_, shade_fx_, shade_style_;
    std::string options_;      // the program's build options
    std::string style_source_; // the generated code shade_style_ was built from
    int width_ = 0, height_ = 0;
    std::uint32_t instances_ = 0, tiles_x_ = 0, tiles_y_ = 0;
    std::vector<std::uint32_t> pages_; // pool pages of the scene, in kernel argument order
    float background_[4] = {0, 0, 0, 1};
    bool effects_ = false, styled_ = false;
    cl::Buffer geo0_, geo1_, color_, slot_, tile_counts_, tile_offsets_, tile_fill_, list_, fx_;
    cl::Buffer frame_buffer_;
    cl::Image2D frame_image_;
};

} // namespace noc

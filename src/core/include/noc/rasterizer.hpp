#pragma once
// The real-time renderer (SPEC §5, kernels/rasterizer.cl): a tiled compute rasterizer that
// bins instances into 32×32 screen tiles (per-tile counts and a prefix sum on the device),
// orders each tile's list by depth, and shades every pixel by compositing its tile's instances
// far to near, premultiplied "over", sampling the texture pool through its backend, into an
// RGBA8 frame (an image2d on GPUs, a packed buffer on CPU devices).
#include "noc/scene.hpp"
#include "noc/texture_pool.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

enum class FrameBackend { Image, Buffer };
FrameBackend default_frame_backend(const DeviceInfo& device);

// The shading kernel's shape: a work-item per pixel (GPUs), or per 16-pixel span with explicit
// float16 vectors (CPU devices; needs the buffer pool and the buffer frame).
enum class ShadeShape { Pixel, Span };
ShadeShape default_shade_shape(const DeviceInfo& device, PoolBackend pool, FrameBackend frame);

struct RasterTimings {
    double bin_s = 0;        // counting, prefix sum, scatter and per-tile depth sort
    double shade_s = 0;      // pixels
    double total_s = 0;      // wall time of the frame, launches to completion
    std::uint64_t pairs = 0; // (instance, tile) pairs binned
};

constexpr int kRasterTile = 32;

class Rasterizer {
  public:
    Rasterizer(Runtime& runtime, PoolBackend pool_backend, FrameBackend frame_backend);
    Rasterizer(Runtime& runtime, PoolBackend pool_backend, FrameBackend frame_backend,
               ShadeShape shape);

    // Uploads the instances; texture_slots[t] is where scene texture t lives in the pool (all on
    // one page). Sizes the binning buffers for this scene.
    void set_scene(const Scene& scene, const std::vector<PoolSlot>& texture_slots);
    // Renders one frame with the textures of `pool` (spread r and threshold of SPEC §5).
    RasterTimings render(const TexturePool& pool, float threshold = 0.5f, float spread = 4.0f);
    // The last frame, RGBA8 packed little-endian (R in the low byte), top row first.
    std::vector<std::uint32_t> read_frame();

  private:
    Runtime* runtime_;
    PoolBackend pool_backend_;
    FrameBackend frame_backend_;
    ShadeShape shape_;
    cl::Kernel count_, scan_, scatter_, sort_, shade_, shade_fx_;
    std::string options_; // the program's build options
    int width_ = 0, height_ = 0;
    std::uint32_t instances_ = 0, tiles_x_ = 0, tiles_y_ = 0, page_ = 0;
    float background_[4] = {0, 0, 0, 1};
    EffectStyle effects_;
    cl::Buffer geo0_, geo1_, color_, slot_, tile_counts_, tile_offsets_, fill_, list_;
    cl::Buffer frame_buffer_;
    cl::Image2D frame_image_;
};

// The plain C++ twin: textures[t] is scene texture t (size×size, top row first).
std::vector<std::uint32_t> render_scene_reference(const Scene& scene,
                                                  const std::vector<std::vector<float>>& textures,
                                                  int size, float threshold = 0.5f,
                                                  float spread = 4.0f);

} // namespace noc

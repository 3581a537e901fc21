#pragma once
// Host side of kernels/render/rasterizer_backward.cl: the real-time renderer's backward pass for
// edit feedback on a frame (docs/design.md, "Edit feedback"). A smooth L1 loss between a scene's
// frame and a target frame, and d(loss)/d(texel) of every texture the scene draws, through the
// premultiplied "over" of each pixel's instances and their effect layers. Buffer pool only (the
// textures being edited live in one buffer). Deterministic: fixed-order sums, no atomics.
// Twin: scene_backward_reference.hpp.
#include "noc/export/noc_core_export.h"
#include "noc/render/rasterizer.hpp"
#include "noc/render/scene_backward_reference.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// Each instance's texel gradient is summed on its own before the instances of a texture are
// added up: instances × size² floats, at most this many.
constexpr std::size_t kMaxInstanceTexels = std::size_t{1} << 26;

class NOC_CORE_EXPORT RasterizerBackward {
  public:
    explicit RasterizerBackward(Runtime& runtime);

    // Bins `scene` (once: the instances do not move between steps) and sizes the gradient
    // windows; scene texture t is texture t (t < textures)
    // of the buffers given to loss_gradient. Throws InvalidArgument before any allocation for a
    // scene the rasterizer refuses or whose windows exceed 2^27 pixels in all.
    void set_scene(const Scene& scene, std::uint32_t textures);
    // The frame the loss compares with: 4 floats a pixel (premultiplied RGBA), top row first.
    void set_target(const std::vector<float>& target);

    // loss = scale · Σ_pixels Σ_RGBA smoothL1_beta(frame − target) of the frame drawn from
    // `textures` (the scene's textures × size² floats, top row first); writes d(loss)/d(texel)
    // into dtex (the same shape) and returns the loss (waits for the device).
    double loss_gradient(const cl::Buffer& textures, int size, const cl::Buffer& dtex, double beta,
                         double scale, float threshold = 0.5f,
                         float spread = static_cast<float>(kDefaultSpread));
    // The same from and to host memory (tests).
    SceneLossGradient loss_gradient(const std::vector<std::vector<float>>& textures, int size,
                                    double beta, double scale, float threshold = 0.5f,
                                    float spread = static_cast<float>(kDefaultSpread));

    // Device seconds of the last loss_gradient: pixels, scatter, reduce (the scene is binned
    // once, by set_scene).
    double last_seconds() const { return seconds_; }

  private:
    Kernel& pixels() { return effects_ ? pixels_fx_ : pixels_; }
    Runtime* runtime_;
    Rasterizer raster_;
    Kernel pixels_, scatter_, reduce_, pixels_fx_, scatter_fx_;
    bool effects_ = false;
    int width_ = 0, height_ = 0;
    std::uint32_t textures_ = 0;
    std::uint64_t cells_ = 0;
    double seconds_ = 0;
    std::size_t dinst_bytes_ = 0;
    cl::Buffer target_, windows_, bins_, cells_buf_, pixel_loss_, tex_offsets_, tex_instances_,
        dinst_;
};

} // namespace noc

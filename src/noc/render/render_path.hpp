#pragma once
// Host side of kernels/render/render_path.cl: the alpha test and blend of render_reference.hpp
// on the device, through an image2d_t, a layer of an image2d_array_t, or a texture pool slot
// with either backend.
#include "noc/export/noc_core_export.h"
#include "noc/inference/texture_pool.hpp"
#include "noc/render/render_reference.hpp"
#include "noc/runtime/launch.hpp"

#include <vector>

namespace noc {

class NOC_CORE_EXPORT RenderPath {
  public:
    explicit RenderPath(Runtime& runtime);

    // Renders an S×S texture (top row first) through an image2d_t; returns out_w×out_h
    // floats, top row first.
    std::vector<float> render(const std::vector<float>& texture, int tex_size, int out_w, int out_h,
                              const RenderSettings& settings = {});
    // The same through layer `layer` of an image2d_array_t holding `layers` (each S×S).
    std::vector<float> render_array_layer(const std::vector<std::vector<float>>& layers,
                                          int tex_size, int layer, int out_w, int out_h,
                                          const RenderSettings& settings = {});

    // A texture of the pool, through its backend: hardware sampling of an image2d_array layer,
    // or manual bilinear from a buffer page. Returns out_w×out_h floats, top row first.
    std::vector<float> render_slot(const TexturePool& pool, PoolSlot slot, int out_w, int out_h,
                                   const RenderSettings& settings = {});

    // The buffer form on the device, without a transfer: textures slot .. slot + count - 1 of a
    // buffer page (slots × size² floats) rendered into `out` (count images of out_w × out_h
    // floats, back to back); enqueued, not waited for (edit feedback chains it with its
    // backward pass).
    void render_page(const cl::Buffer& page, std::uint32_t slot, int size, int out_w, int out_h,
                     const RenderSettings& settings, const cl::Buffer& out,
                     std::uint32_t count = 1);

  private:
    void require_images() const;
    std::vector<float> read_output(const cl::Buffer& out, std::size_t pixels);
    Runtime* runtime_;
    Kernel image2d_kernel_;
    Kernel array_kernel_;
    Kernel buffer_kernel_;
};

} // namespace noc

#pragma once
// Host side of kernels/render/render_backward.cl: the render path's backward pass, from a
// gradient on the rendered image to the texels of a buffer-pool texture (docs/design.md, "Edit
// feedback"). Twin: render_alpha_backward_reference() in render_reference.hpp.
#include "noc/export/noc_core_export.h"
#include "noc/render/render_reference.hpp"
#include "noc/runtime/launch.hpp"

#include <cstdint>
#include <vector>

namespace noc {

class NOC_CORE_EXPORT RenderBackward {
  public:
    explicit RenderBackward(Runtime& runtime);

    // d(loss)/d(texel) of textures slot .. slot + count - 1 of a buffer page (slots × size²
    // floats) for d(loss)/d(pixel) = dout (count images of out_w × out_h floats) of
    // RenderPath::render_page with the same settings, written to the same slots of dpage;
    // enqueued, not waited for.
    void texel_gradient(const cl::Buffer& page, std::uint32_t slot, int size, int out_w, int out_h,
                        const RenderSettings& settings, const cl::Buffer& dout,
                        const cl::Buffer& dpage, std::uint32_t count = 1);
    // The same from and to host memory (tests).
    std::vector<float> texel_gradient(const std::vector<float>& texture, int size, int out_w,
                                      int out_h, const RenderSettings& settings,
                                      const std::vector<float>& dout);

  private:
    Runtime* runtime_;
    Kernel kernel_;
};

} // namespace noc

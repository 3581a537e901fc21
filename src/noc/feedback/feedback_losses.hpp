#pragma once
// Host side of kernels/feedback/feedback.cl: the smooth L1 losses of image feedback (the image
// term against a target image, the reconstruction term against a target field) and Adam on
// texels, with their C++ twins.
#include "noc/export/noc_core_export.h"
#include "noc/model/adam_state.hpp"
#include "noc/model/training_settings.hpp"
#include "noc/runtime/launch.hpp"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT LossRows {
    cl::Buffer row_loss; // one float per row
    std::uint32_t rows = 0;
};

class NOC_CORE_EXPORT FeedbackKernels {
  public:
    explicit FeedbackKernels(Runtime& runtime);

    // d(scale * smoothL1(a - b))/d(a) into grad (added when accumulate); a, b, grad: rows × width
    // floats. Enqueued; sum_rows() waits and returns the loss.
    void smooth_l1(const cl::Buffer& a, const cl::Buffer& b, std::uint32_t width,
                   std::uint32_t rows, double beta, double scale, bool accumulate,
                   const cl::Buffer& grad, LossRows& loss);
    double sum_rows(const LossRows& loss);

    // One Adam step at learning rate lr on n texels (moments of at least n floats; their step
    // count advances), clamped to [0, 1].
    void texel_adam(const cl::Buffer& tex, AdamMoments& moments, const cl::Buffer& grad,
                    std::uint32_t n, double lr);

    // Holds n texels to their masks (MaskState bytes): band texels keep their value, interior
    // ones become 1 and exterior ones 0 — or, for a gradient, 0 outside the band.
    void mask_texels(const cl::Buffer& tex, const cl::Buffer& masks, std::uint32_t n,
                     bool gradient);

  private:
    Runtime* runtime_;
    Kernel smooth_l1_, adam_, mask_;
};

// Twins. The loss scale * sum smoothL1(a - b), its gradient written (or added) into grad.
NOC_CORE_EXPORT double smooth_l1_reference(const std::vector<float>& a, const std::vector<float>& b,
                                           double beta, double scale, bool accumulate,
                                           std::vector<double>& grad);
NOC_CORE_EXPORT void mask_texels_reference(std::vector<float>& tex,
                                           const std::vector<std::uint8_t>& masks, bool gradient);
NOC_CORE_EXPORT void texel_adam_reference(std::vector<float>& tex, std::vector<float>& m,
                                          std::vector<float>& v, const std::vector<double>& grad,
                                          double lr, int t, const AdamSettings& adam);

} // namespace noc

#include "noc/feedback/feedback_losses.hpp"

#include "noc/model/model_reference.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

FeedbackKernels::FeedbackKernels(Runtime& runtime) : runtime_(&runtime) {
    cl::Program p =
        build_program(runtime, {"model/smooth_l1.cl", "model/adam.cl", "feedback/feedback.cl"});
    smooth_l1_ = Kernel(runtime, p, "smooth_l1_rows");
    adam_ = Kernel(runtime, p, "texel_adam");
    mask_ = Kernel(runtime, p, "mask_texels");
}

void FeedbackKernels::smooth_l1(const cl::Buffer& a, const cl::Buffer& b, std::uint32_t width,
                                std::uint32_t rows, double beta, double scale, bool accumulate,
                                const cl::Buffer& grad, LossRows& loss) {
    if (loss.rows != rows) {
        loss.row_loss = device_buffer(*runtime_, std::size_t(rows) * sizeof(float), "loss rows");
        loss.rows = rows;
    }
    const LaunchShape sh =
        smooth_l1_.shape(cl::NDRange(rows), cl::NDRange(launch_params(runtime_->info()).row_local));
    smooth_l1_.launch(sh.global, sh.local, a, b, static_cast<cl_uint>(width),
                      static_cast<cl_uint>(rows), static_cast<float>(beta),
                      static_cast<float>(scale), static_cast<cl_uint>(accumulate ? 1 : 0), grad,
                      loss.row_loss);
}

double FeedbackKernels::sum_rows(const LossRows& loss) {
    std::vector<float> r = download<float>(*runtime_, loss.row_loss, loss.rows, "loss rows");
    double sum = 0;
    for (float x : r)
        sum += x;
    return sum;
}

void FeedbackKernels::texel_adam(const cl::Buffer& tex, AdamMoments& moments,
                                 const cl::Buffer& grad, std::uint32_t n, double lr) {
    if (n > moments.floats())
        throw Error(ErrorKind::InvalidArgument, "texel_adam: " + std::to_string(n) +
                                                    " texels for moments of " +
                                                    std::to_string(moments.floats()));
    const LaunchShape sh =
        adam_.shape(cl::NDRange(n), cl::NDRange(launch_params(runtime_->info()).adam_local));
    adam_.launch(sh.global, sh.local, tex, moments.m(), moments.v(), grad, static_cast<cl_uint>(n),
                 moments.next(lr));
}

void FeedbackKernels::mask_texels(const cl::Buffer& tex, const cl::Buffer& masks, std::uint32_t n,
                                  bool gradient) {
    const LaunchShape sh =
        mask_.shape(cl::NDRange(n), cl::NDRange(launch_params(runtime_->info()).mask_local));
    mask_.launch(sh.global, sh.local, tex, masks, n, static_cast<cl_uint>(gradient));
}

void mask_texels_reference(std::vector<float>& tex, const std::vector<std::uint8_t>& masks,
                           bool gradient) {
    if (tex.size() != masks.size())
        throw Error(ErrorKind::InvalidArgument, "mask_texels: one mask byte per texel");
    for (std::size_t i = 0; i < tex.size(); ++i)
        if (masks[i] != mask_byte(MaskState::Band))
            tex[i] = !gradient && masks[i] == mask_byte(MaskState::Interior) ? 1.0f : 0.0f;
}

double smooth_l1_reference(const std::vector<float>& a, const std::vector<float>& b, double beta,
                           double scale, bool accumulate, std::vector<double>& grad) {
    if (a.size() != b.size())
        throw Error(ErrorKind::InvalidArgument, "smooth_l1_reference: sizes do not match");
    if (!accumulate) grad.assign(a.size(), 0.0);
    if (grad.size() != a.size())
        throw Error(ErrorKind::InvalidArgument, "smooth_l1_reference: sizes do not match");
    double loss = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        double g;
        loss += scale * ref_smooth_l1(double(a[i]) - b[i], beta, &g);
        grad[i] += scale * g;
    }
    return loss;
}

void texel_adam_reference(std::vector<float>& tex, std::vector<float>& m, std::vector<float>& v,
                          const std::vector<double>& grad, double lr, int t,
                          const AdamSettings& adam) {
    ref_adam_step(tex, m, v, grad, lr, t, adam);
    for (float& x : tex)
        x = std::clamp(x, 0.0f, 1.0f);
}

} // namespace noc

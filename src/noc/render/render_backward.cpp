#include "noc/render/render_backward.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

namespace noc {

RenderBackward::RenderBackward(Runtime& runtime) : runtime_(&runtime) {
    cl::Program program =
        build_program(runtime, {"render/render_path.cl", "render/render_backward.cl"});
    kernel_ = Kernel(runtime, program, "render_alpha_backward_buffer");
}

void RenderBackward::texel_gradient(const cl::Buffer& page, std::uint32_t slot, int size, int out_w,
                                    int out_h, const RenderSettings& s, const cl::Buffer& dout,
                                    const cl::Buffer& dpage, std::uint32_t count) {
    check_render_sizes(std::size_t(size) * size, size, out_w, out_h);
    const float k = render_pixels_per_texel(s, size, out_w, out_h);
    const LaunchParams& lp = launch_params(runtime_->info());
    const LaunchShape sh = kernel_.shape(cl::NDRange(size, size, count),
                                         cl::NDRange(lp.alpha_local_x, lp.alpha_local_y, 1));
    kernel_.launch(sh.global, sh.local, page, static_cast<cl_uint>(slot),
                   static_cast<cl_uint>(size), static_cast<cl_uint>(out_w),
                   static_cast<cl_uint>(out_h), s.threshold, s.spread, k, s.foreground,
                   s.background, dout, dpage);
}

std::vector<float> RenderBackward::texel_gradient(const std::vector<float>& texture, int size,
                                                  int out_w, int out_h, const RenderSettings& s,
                                                  const std::vector<float>& dout) {
    check_render_sizes(texture.size(), size, out_w, out_h);
    if (dout.size() != std::size_t(out_w) * out_h)
        throw Error(ErrorKind::InvalidArgument, "render backward: one gradient per pixel");
    Runtime& rt = *runtime_;
    cl::Buffer page = upload(rt, texture, "a texture to differentiate");
    cl::Buffer d = upload(rt, dout, "an image gradient");
    cl::Buffer dpage =
        device_buffer(rt, texture.size() * sizeof(float), "a texel gradient", Access::WriteOnly);
    texel_gradient(page, 0, size, out_w, out_h, s, d, dpage);
    return download<float>(rt, dpage, texture.size(), "a texel gradient");
}

} // namespace noc

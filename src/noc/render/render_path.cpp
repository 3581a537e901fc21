#include "noc/render/render_path.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

#include <string>

namespace noc {

namespace {
const cl::ImageFormat kTexelFormat(CL_R, CL_FLOAT);
}

namespace {
// The launch of `kernel` over `extent` (a pixel a work-item) in the launch table's work-groups.
LaunchShape alpha_shape(const Runtime& rt, const Kernel& kernel, const cl::NDRange& extent) {
    const LaunchParams& lp = launch_params(rt.info());
    return extent.dimensions() == 3
               ? kernel.shape(extent, cl::NDRange(lp.alpha_local_x, lp.alpha_local_y, 1))
               : kernel.shape(extent, cl::NDRange(lp.alpha_local_x, lp.alpha_local_y));
}
} // namespace

void RenderPath::require_images() const {
    if (!runtime_->info().image_support)
        throw Error(ErrorKind::InvalidArgument, "device " + runtime_->info().name +
                                                    " has no image support: use the buffer pool");
}

RenderPath::RenderPath(Runtime& runtime) : runtime_(&runtime) {
    cl::Program program = build_program(runtime, {"render/render_path.cl"});
    buffer_kernel_ = Kernel(runtime, program, "render_alpha_buffer");
    // The image kernels only where the device has images; the buffer path works everywhere.
    if (runtime.info().image_support) {
        image2d_kernel_ = Kernel(runtime, program, "render_alpha_image2d");
        array_kernel_ = Kernel(runtime, program, "render_alpha_image2d_array");
    }
}

std::vector<float> RenderPath::read_output(const cl::Buffer& out, std::size_t pixels) {
    return download<float>(*runtime_, out, pixels, "a rendered image");
}

std::vector<float> RenderPath::render_slot(const TexturePool& pool, PoolSlot slot, int out_w,
                                           int out_h, const RenderSettings& s) {
    const std::size_t pixels = static_cast<std::size_t>(out_w) * out_h;
    cl::Buffer out =
        device_buffer(*runtime_, pixels * sizeof(float), "a rendered image", Access::WriteOnly);
    const float k = render_pixels_per_texel(s, pool.size(), out_w, out_h);
    if (pool.backend() == PoolBackend::Image) {
        require_images();
        const LaunchShape sh = alpha_shape(*runtime_, array_kernel_, cl::NDRange(out_w, out_h));
        array_kernel_.launch(sh.global, sh.local, pool.image_page(slot.page),
                             static_cast<cl_int>(slot.slot), static_cast<cl_uint>(out_w),
                             static_cast<cl_uint>(out_h), s.threshold, s.spread, k, s.foreground,
                             s.background, out);
    } else {
        render_page(pool.buffer_page(slot.page), slot.slot, pool.size(), out_w, out_h, s, out);
    }
    return read_output(out, pixels);
}

std::vector<float> RenderPath::render(const std::vector<float>& texture, int tex_size, int out_w,
                                      int out_h, const RenderSettings& s) {
    check_render_sizes(texture.size(), tex_size, out_w, out_h);
    require_images();
    const std::size_t pixels = static_cast<std::size_t>(out_w) * out_h;
    std::string what = "a " + std::to_string(tex_size) + "^2 texture to render";
    cl::Image2D img = device_image2d(*runtime_, kTexelFormat, tex_size, tex_size, what,
                                     Access::ReadOnly, texture.data());
    cl::Buffer out =
        device_buffer(*runtime_, pixels * sizeof(float), "a rendered image", Access::WriteOnly);
    const LaunchShape sh = alpha_shape(*runtime_, image2d_kernel_, cl::NDRange(out_w, out_h));
    image2d_kernel_.launch(sh.global, sh.local, img, static_cast<cl_uint>(out_w),
                           static_cast<cl_uint>(out_h), s.threshold, s.spread,
                           render_pixels_per_texel(s, tex_size, out_w, out_h), s.foreground,
                           s.background, out);
    return read_output(out, pixels);
}

std::vector<float> RenderPath::render_array_layer(const std::vector<std::vector<float>>& layers,
                                                  int tex_size, int layer, int out_w, int out_h,
                                                  const RenderSettings& s) {
    if (layers.empty() || layer < 0 || layer >= static_cast<int>(layers.size()))
        throw Error(ErrorKind::InvalidArgument, "render: layer out of range");
    require_images();
    std::size_t per = static_cast<std::size_t>(tex_size) * tex_size;
    std::vector<float> stacked;
    stacked.reserve(per * layers.size());
    for (const std::vector<float>& l : layers) {
        check_render_sizes(l.size(), tex_size, out_w, out_h);
        stacked.insert(stacked.end(), l.begin(), l.end());
    }
    const std::size_t pixels = static_cast<std::size_t>(out_w) * out_h;
    cl::Image2DArray img =
        device_image2d_array(*runtime_, kTexelFormat, layers.size(), tex_size, tex_size,
                             "textures to render", Access::ReadOnly, stacked.data());
    cl::Buffer out =
        device_buffer(*runtime_, pixels * sizeof(float), "a rendered image", Access::WriteOnly);
    const LaunchShape sh = alpha_shape(*runtime_, array_kernel_, cl::NDRange(out_w, out_h));
    array_kernel_.launch(sh.global, sh.local, img, static_cast<cl_int>(layer),
                         static_cast<cl_uint>(out_w), static_cast<cl_uint>(out_h), s.threshold,
                         s.spread, render_pixels_per_texel(s, tex_size, out_w, out_h), s.foreground,
                         s.background, out);
    return read_output(out, pixels);
}

void RenderPath::render_page(const cl::Buffer& page, std::uint32_t slot, int size, int out_w,
                             int out_h, const RenderSettings& s, const cl::Buffer& out,
                             std::uint32_t count) {
    check_render_sizes(std::size_t(size) * size, size, out_w, out_h);
    const float k = render_pixels_per_texel(s, size, out_w, out_h);
    const LaunchShape sh = alpha_shape(*runtime_, buffer_kernel_, cl::NDRange(out_w, out_h, count));
    buffer_kernel_.launch(sh.global, sh.local, page, static_cast<cl_uint>(slot),
                          static_cast<cl_uint>(size), static_cast<cl_uint>(out_w),
                          static_cast<cl_uint>(out_h), s.threshold, s.spread, k, s.foreground,
                          s.background, out);
}

} // namespace noc

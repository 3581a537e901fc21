#include "noc/render_path.hpp"

#include "noc/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace noc {

namespace {

void check_sizes(std::size_t texels, int tex_size, int out_w, int out_h) {
    if (tex_size < 1 || tex_size > 16384 || out_w < 1 || out_h < 1 || out_w > 65536 ||
        out_h > 65536)
        throw Error(ErrorKind::InvalidArgument, "render: texture size " + std::to_string(tex_size) +
                                                    " or output size " + std::to_string(out_w) +
                                                    "x" + std::to_string(out_h) + " out of range");
    if (texels != static_cast<std::size_t>(tex_size) * tex_size)
        throw Error(ErrorKind::InvalidArgument, "render: texture holds " + std::to_string(texels) +
                                                    " texels, expected " +
                                                    std::to_string(tex_size) + "^2");
}

const cl::ImageFormat kFormat(CL_R, CL_FLOAT);

} // namespace

void RenderPath::require_images() const {
    if (!runtime_->info().image_support)
        throw Error(ErrorKind::InvalidArgument, "device " + runtime_->info().name +
                                                    " has no image support: use the buffer pool");
}

float render_pixels_per_texel(const RenderSettings& s, int tex_size, int out_w, int out_h) {
    if (s.pixels_per_texel > 0) return s.pixels_per_texel;
    // Non-square outputs take the smaller scale: the softer of the two edges.
    return static_cast<float>(std::min(out_w, out_h)) / static_cast<float>(tex_size);
}

RenderPath::RenderPath(Runtime& runtime) : runtime_(&runtime) {
    buffer_kernel_ = runtime.kernel({"render.cl"}, "render_alpha_buffer");
    // The image kernels only where the device has images; the buffer path works everywhere.
    if (runtime.info().image_support) {
        image2d_kernel_ = runtime.kernel({"render.cl"}, "render_alpha_image2d");
        array_kernel_ = runtime.kernel({"render.cl"}, "render_alpha_image2d_array");
    }
}

void RenderPath::render_slot(const TexturePool& pool, PoolSlot slot, cl::Buffer& out, int out_w,
                             int out_h, const RenderSettings& s) {
    if (pool.backend() == PoolBackend::Image) {
        render(pool.image_page(slot.page), pool.size(), static_cast<int>(slot.slot), out, out_w,
               out_h, s);
        return;
    }
    try {
        cl::Kernel& k = buffer_kernel_;
        k.setArg(0, pool.buffer_page(slot.page));
        k.setArg(1, static_cast<cl_uint>(slot.slot));
        k.setArg(2, static_cast<cl_uint>(pool.size()));
        k.setArg(3, static_cast<cl_uint>(out_w));
        k.setArg(4, static_cast<cl_uint>(out_h));
        k.setArg(5, s.threshold);
        k.setArg(6, s.spread);
        k.setArg(7, render_pixels_per_texel(s, pool.size(), out_w, out_h));
        k.setArg(8, s.foreground);
        k.setArg(9, s.background);
        k.setArg(10, out);
        runtime_->queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(out_w, out_h),
                                               cl::NullRange);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "render_alpha_buffer");
    }
}

std::vector<float> RenderPath::render_slot(const TexturePool& pool, PoolSlot slot, int out_w,
                                           int out_h, const RenderSettings& s) {
    std::vector<float> result(static_cast<std::size_t>(out_w) * out_h);
    try {
        cl::Buffer out(runtime_->context(), CL_MEM_WRITE_ONLY, result.size() * sizeof(float));
        render_slot(pool, slot, out, out_w, out_h, s);
        runtime_->queue().enqueueReadBuffer(out, CL_TRUE, 0, result.size() * sizeof(float),
                                            result.data());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "rendering a texture pool slot");
    }
    return result;
}

void RenderPath::render(const cl::Image2D& texture, int tex_size, cl::Buffer& out, int out_w,
                        int out_h, const RenderSettings& s) {
    require_images();
    try {
        cl::Kernel& k = image2d_kernel_;
        k.setArg(0, texture);
        k.setArg(1, static_cast<cl_uint>(out_w));
        k.setArg(2, static_cast<cl_uint>(out_h));
        k.setArg(3, s.threshold);
        k.setArg(4, s.spread);
        k.setArg(5, render_pixels_per_texel(s, tex_size, out_w, out_h));
        k.setArg(6, s.foreground);
        k.setArg(7, s.background);
        k.setArg(8, out);
        runtime_->queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(out_w, out_h),
                                               cl::NullRange);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "render_alpha_image2d");
    }
}

void RenderPath::render(const cl::Image2DArray& texture, int tex_size, int layer, cl::Buffer& out,
                        int out_w, int out_h, const RenderSettings& s) {
    require_images();
    try {
        cl::Kernel& k = array_kernel_;
        k.setArg(0, texture);
        k.setArg(1, static_cast<cl_int>(layer));
        k.setArg(2, static_cast<cl_uint>(out_w));
        k.setArg(3, static_cast<cl_uint>(out_h));
        k.setArg(4, s.threshold);
        k.setArg(5, s.spread);
        k.setArg(6, render_pixels_per_texel(s, tex_size, out_w, out_h));
        k.setArg(7, s.foreground);
        k.setArg(8, s.background);
        k.setArg(9, out);
        runtime_->queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(out_w, out_h),
                                               cl::NullRange);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "render_alpha_image2d_array");
    }
}

std::vector<float> RenderPath::render(const std::vector<float>& texture, int tex_size, int out_w,
                                      int out_h, const RenderSettings& s) {
    check_sizes(texture.size(), tex_size, out_w, out_h);
    std::vector<float> result(static_cast<std::size_t>(out_w) * out_h);
    try {
        cl::Image2D img(runtime_->context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, kFormat,
                        tex_size, tex_size, 0, const_cast<float*>(texture.data()));
        cl::Buffer out(runtime_->context(), CL_MEM_WRITE_ONLY, result.size() * sizeof(float));
        render(img, tex_size, out, out_w, out_h, s);
        runtime_->queue().enqueueReadBuffer(out, CL_TRUE, 0, result.size() * sizeof(float),
                                            result.data());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "rendering a " + std::to_string(tex_size) + "^2 texture through image2d");
    }
    return result;
}

std::vector<float> RenderPath::render_array_layer(const std::vector<std::vector<float>>& layers,
                                                  int tex_size, int layer, int out_w, int out_h,
                                                  const RenderSettings& s) {
    if (layers.empty() || layer < 0 || layer >= static_cast<int>(layers.size()))
        throw Error(ErrorKind::InvalidArgument, "render: layer out of range");
    std::size_t per = static_cast<std::size_t>(tex_size) * tex_size;
    std::vector<float> stacked;
    stacked.reserve(per * layers.size());
    for (const std::vector<float>& l : layers) {
        check_sizes(l.size(), tex_size, out_w, out_h);
        stacked.insert(stacked.end(), l.begin(), l.end());
    }
    std::vector<float> result(static_cast<std::size_t>(out_w) * out_h);
    try {
        cl::Image2DArray img(runtime_->context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, kFormat,
                             layers.size(), tex_size, tex_size, 0, 0, stacked.data());
        cl::Buffer out(runtime_->context(), CL_MEM_WRITE_ONLY, result.size() * sizeof(float));
        render(img, tex_size, layer, out, out_w, out_h, s);
        runtime_->queue().enqueueReadBuffer(out, CL_TRUE, 0, result.size() * sizeof(float),
                                            result.data());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "rendering layer " + std::to_string(layer) + " of an image2d_array");
    }
    return result;
}

double bilinear_reference(const float* texture, int size, double x, double y) {
    auto at = [&](int col, int row) {
        col = std::clamp(col, 0, size - 1);
        row = std::clamp(row, 0, size - 1);
        return double(texture[static_cast<std::size_t>(row) * size + col]);
    };
    int i0 = static_cast<int>(std::floor(x)), j0 = static_cast<int>(std::floor(y));
    double fu = x - i0, fv = y - j0;
    return (1 - fv) * ((1 - fu) * at(i0, j0) + fu * at(i0 + 1, j0)) +
           fv * ((1 - fu) * at(i0, j0 + 1) + fu * at(i0 + 1, j0 + 1));
}

std::vector<float> render_alpha_reference(const std::vector<float>& texture, int tex_size,
                                          int out_w, int out_h, const RenderSettings& s) {
    check_sizes(texture.size(), tex_size, out_w, out_h);
    double k = render_pixels_per_texel(s, tex_size, out_w, out_h);
    std::vector<float> out(static_cast<std::size_t>(out_w) * out_h);
    for (int y = 0; y < out_h; ++y)
        for (int x = 0; x < out_w; ++x) {
            // Texel-centre convention: texel i covers [i, i + 1) with its value at i + 0.5.
            double sdf =
                bilinear_reference(texture.data(), tex_size, (x + 0.5) / out_w * tex_size - 0.5,
                                   (y + 0.5) / out_h * tex_size - 0.5);
            double o = std::clamp((sdf - s.threshold) * 2.0 * s.spread * k + 0.5, 0.0, 1.0);
            out[static_cast<std::size_t>(y) * out_w + x] =
                static_cast<float>(s.foreground * o + s.background * (1 - o));
        }
    return out;
}

} // namespace noc

#include "noc/render/rasterizer_backward.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

namespace {
const std::vector<std::string> kSources = {"model/smooth_l1.cl", "render/render_path.cl",
                                           "render/rasterizer.cl", "render/rasterizer_backward.cl"};
}

RasterizerBackward::RasterizerBackward(Runtime& rt)
    : runtime_(&rt), raster_(rt, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Pixel) {
    cl::Program prog = build_program(rt, kSources, raster_.build_options());
    pixels_ = Kernel(rt, prog, "raster_backward_pixels");
    scatter_ = Kernel(rt, prog, "raster_backward_scatter");
    reduce_ = Kernel(rt, prog, "raster_backward_reduce");
}

void RasterizerBackward::set_scene(const Scene& scene, std::uint32_t textures) {
    if (textures == 0 || textures > (1u << 20))
        throw Error(ErrorKind::InvalidArgument,
                    "rasterizer backward: 1 to 2^20 textures, not " + std::to_string(textures));
    if (!scene.styles.empty())
        throw Error(ErrorKind::InvalidArgument,
                    "rasterizer backward: edit feedback has no gradient through style graphs; "
                    "use the fixed effects");
    std::vector<PoolSlot> slots(textures);
    for (std::uint32_t t = 0; t < textures; ++t)
        slots[t] = {0, t};
    raster_.set_scene(scene, slots); // validates the frame and every instance
    raster_.bin(); // once: the instances stay where they are for every loss_gradient
    Runtime& rt = *runtime_;
    effects_ = scene.effects.any();
    if (effects_ && !pixels_fx_) {
        cl::Program fx = build_program(rt, kSources, raster_.build_options() + " -DNOC_EFFECTS=1");
        pixels_fx_ = Kernel(rt, fx, "raster_backward_pixels");
        scatter_fx_ = Kernel(rt, fx, "raster_backward_scatter");
    }
    width_ = scene.width;
    height_ = scene.height;
    textures_ = textures;
    // Each instance's window: its bounding box on the frame with a pixel of margin.
    const std::size_t n = scene.instances.size();
    std::vector<NocGradWindow> windows(std::max<std::size_t>(n, 1),
                                       NocGradWindow{0, 0, -1, -1, 0, {}});
    std::uint64_t cells = 0;
    std::vector<std::vector<cl_uint>> by_texture(textures);
    for (std::size_t i = 0; i < n; ++i) {
        const GlyphInstance& g = scene.instances[i];
        double e =
            0.5 * g.size * (std::fabs(std::cos(g.rotation)) + std::fabs(std::sin(g.rotation)));
        double x0 = std::max(0.0, std::floor(g.x - e) - 1),
               y0 = std::max(0.0, std::floor(g.y - e) - 1);
        double x1 = std::min(width_ - 1.0, std::ceil(g.x + e) + 1),
               y1 = std::min(height_ - 1.0, std::ceil(g.y + e) + 1);
        if (x1 >= x0 && y1 >= y0) {
            windows[i] = NocGradWindow{
                int(x0), int(y0), int(x1), int(y1), static_cast<unsigned int>(cells), {}};
            cells += std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1);
            if (cells > (std::uint64_t{1} << 27))
                throw Error(ErrorKind::InvalidArgument,
                            "rasterizer backward: the instances' windows hold more than 2^27 "
                            "pixels in all; use fewer or smaller instances");
            by_texture[g.texture].push_back(static_cast<cl_uint>(i));
        }
    }
    std::vector<cl_uint> tex_offsets(1, 0), tex_instances;
    for (const std::vector<cl_uint>& list : by_texture) {
        tex_instances.insert(tex_instances.end(), list.begin(), list.end());
        tex_offsets.push_back(static_cast<cl_uint>(tex_instances.size()));
    }
    if (tex_instances.empty()) tex_instances.push_back(0);
    cells_ = std::max<std::uint64_t>(cells, 1);
    const std::string what = "the backward pass of a scene of " + std::to_string(n) + " instances";
    windows_ = upload(rt, windows, what);
    // The tile lists as one buffer, offsets then instances (the kernel's `bins`): the instances
    // do not move while the scene is set.
    const RasterBins b = raster_.bins();
    const std::size_t offsets_bytes =
        (std::size_t(b.tiles_x) * ((height_ + kRasterTile - 1) / kRasterTile) + 1) *
        sizeof(cl_uint);
    const std::size_t list_bytes = b.list.getInfo<CL_MEM_SIZE>();
    bins_ = device_buffer(rt, offsets_bytes + list_bytes, what);
    copy_bytes(rt, b.tile_offsets, 0, bins_, 0, offsets_bytes, what);
    copy_bytes(rt, b.list, 0, bins_, offsets_bytes, list_bytes, what);
    tex_offsets_ = upload(rt, tex_offsets, what);
    tex_instances_ = upload(rt, tex_instances, what);
    cells_buf_ = device_buffer(rt, cells_ * 2 * sizeof(float), what);
    pixel_loss_ = device_buffer(rt, std::size_t(width_) * height_ * sizeof(float), what);
    target_ = cl::Buffer();
}

void RasterizerBackward::set_target(const std::vector<float>& target) {
    if (target.size() != std::size_t(width_) * height_ * 4)
        throw Error(ErrorKind::InvalidArgument,
                    "rasterizer backward: the target holds " + std::to_string(target.size()) +
                        " values, not 4 for each of " + std::to_string(width_) + "x" +
                        std::to_string(height_) + " pixels");
    for (float v : target)
        if (!(v >= 0.0f && v <= 1.0f))
            throw Error(ErrorKind::InvalidArgument,
                        "rasterizer backward: a target value outside [0, 1]");
    target_ = upload(*runtime_, target, "a target frame");
}

double RasterizerBackward::loss_gradient(const cl::Buffer& tex, int size, const cl::Buffer& dtex,
                                         double beta, double scale, float threshold, float spread) {
    if (!target_()) throw Error(ErrorKind::InvalidArgument, "rasterizer backward: no target");
    if (size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument, "rasterizer backward: texture size out of range");
    Runtime& rt = *runtime_;
    const RasterBins b = raster_.bins();
    NocRasterFrame fr = raster_frame(b, static_cast<cl_uint>(size), threshold, spread);
    fr.beta = static_cast<float>(beta);
    fr.scale = static_cast<float>(scale);
    fill_zero(rt, cells_buf_, cells_ * 2 * sizeof(float), "the gradient windows");
    const LaunchParams& lp = launch_params(rt.info());
    const LaunchShape px = pixels().shape(
        cl::NDRange(width_, height_), cl::NDRange(lp.grad_pixel_local_x, lp.grad_pixel_local_y));
    cl::Event e1 = pixels().launch(px.global, px.local, bins_, b.geo0, b.geo1, b.color, b.slot, tex,
                                   tex, tex, tex, tex, tex, tex, tex, b.effects_params, fr, target_,
                                   windows_, cells_buf_, pixel_loss_);
    const std::size_t texels = std::size_t(size) * size;
    const std::size_t per_instance = std::max<std::size_t>(b.instances, 1) * texels;
    if (per_instance > kMaxInstanceTexels)
        throw Error(ErrorKind::InvalidArgument,
                    "rasterizer backward: " + std::to_string(b.instances) + " instances of " +
                        std::to_string(size) + "x" + std::to_string(size) +
                        " textures are more texel gradients than 2^26");
    if (dinst_bytes_ < per_instance * sizeof(float)) {
        dinst_ = device_buffer(rt, per_instance * sizeof(float), "the instances' texel gradients");
        dinst_bytes_ = per_instance * sizeof(float);
    }
    Kernel& scatter = effects_ ? scatter_fx_ : scatter_;
    const LaunchShape sc = scatter.shape(cl::NDRange(std::max<std::uint32_t>(b.instances, 1)),
                                         cl::NDRange(lp.grad_scatter_local));
    const LaunchShape re =
        reduce_.shape(cl::NDRange(texels, textures_), cl::NDRange(lp.grad_reduce_local, 1));
    cl::Event e2 = scatter.launch(sc.global, sc.local, b.instances, static_cast<cl_uint>(size),
                                  b.geo0, b.geo1, b.effects_params, windows_, cells_buf_, dinst_);
    cl::Event e3 = reduce_.launch(re.global, re.local, static_cast<cl_uint>(size), tex_offsets_,
                                  tex_instances_, dinst_, dtex);
    std::vector<float> losses =
        download<float>(rt, pixel_loss_, std::size_t(width_) * height_, "the frame's loss");
    seconds_ = event_seconds(e1) + event_seconds(e2) + event_seconds(e3);
    double loss = 0;
    for (float l : losses) // in order: the same sum every run
        loss += l;
    return loss;
}

SceneLossGradient RasterizerBackward::loss_gradient(const std::vector<std::vector<float>>& textures,
                                                    int size, double beta, double scale,
                                                    float threshold, float spread) {
    if (textures.size() != textures_)
        throw Error(ErrorKind::InvalidArgument, "rasterizer backward: texture count differs");
    Runtime& rt = *runtime_;
    const std::size_t texels = std::size_t(size) * size;
    std::vector<float> flat;
    for (const std::vector<float>& t : textures) {
        if (t.size() != texels)
            throw Error(ErrorKind::InvalidArgument,
                        "rasterizer backward: a texture's size differs");
        flat.insert(flat.end(), t.begin(), t.end());
    }
    cl::Buffer tex = upload(rt, flat, "textures to differentiate");
    cl::Buffer dtex = device_buffer(rt, flat.size() * sizeof(float), "texel gradients");
    SceneLossGradient out;
    out.loss = loss_gradient(tex, size, dtex, beta, scale, threshold, spread);
    std::vector<float> d = download<float>(rt, dtex, flat.size(), "texel gradients");
    for (std::uint32_t t = 0; t < textures_; ++t)
        out.texels.emplace_back(d.begin() + t * texels, d.begin() + (t + 1) * texels);
    return out;
}

} // namespace noc

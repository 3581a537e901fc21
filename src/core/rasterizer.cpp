#include "noc/rasterizer.hpp"
#include "noc/render_path.hpp"

#include "noc/errors.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace noc {

FrameBackend default_frame_backend(const DeviceInfo& d) {
    return d.is_gpu && d.image_support ? FrameBackend::Image : FrameBackend::Buffer;
}

ShadeShape default_shade_shape(const DeviceInfo& d, PoolBackend pool, FrameBackend frame) {
    return !d.is_gpu && pool == PoolBackend::Buffer && frame == FrameBackend::Buffer
               ? ShadeShape::Span
               : ShadeShape::Pixel;
}

Rasterizer::Rasterizer(Runtime& rt, PoolBackend pool_backend, FrameBackend frame_backend)
    : Rasterizer(rt, pool_backend, frame_backend,
                 default_shade_shape(rt.info(), pool_backend, frame_backend)) {}

Rasterizer::Rasterizer(Runtime& rt, PoolBackend pool_backend, FrameBackend frame_backend,
                       ShadeShape shape)
    : runtime_(&rt), pool_backend_(pool_backend), frame_backend_(frame_backend), shape_(shape) {
    if (shape == ShadeShape::Span &&
        (pool_backend != PoolBackend::Buffer || frame_backend != FrameBackend::Buffer))
        throw Error(ErrorKind::InvalidArgument,
                    "rasterizer: the span shading shape needs the buffer pool and buffer frame");
    std::string opts = std::string("-DNOC_TILE_PX=") + std::to_string(kRasterTile) +
                       " -DNOC_POOL_IMAGE=" + (pool_backend == PoolBackend::Image ? "1" : "0") +
                       " -DNOC_FRAME_IMAGE=" + (frame_backend == FrameBackend::Image ? "1" : "0");
    options_ = opts;
    cl::Program prog = rt.program({"render.cl", "rasterizer.cl"}, opts);
    try {
        count_ = cl::Kernel(prog, "bin_count");
        scan_ = cl::Kernel(prog, "scan_tiles");
        scatter_ = cl::Kernel(prog, "bin_scatter");
        sort_ = cl::Kernel(prog, "sort_tiles");
        shade_ = cl::Kernel(prog, shape == ShadeShape::Span ? "shade_span" : "shade");
    } catch (const cl::Error& e) {
        rethrow_cl(e, "creating the rasterizer kernels");
    }
}

void Rasterizer::set_scene(const Scene& scene, const std::vector<PoolSlot>& slots) {
    if (scene.width < 1 || scene.height < 1 || scene.width > 16384 || scene.height > 16384)
        throw Error(ErrorKind::InvalidArgument, "rasterizer: frame size out of range");
    if (scene.instances.size() > (1u << 24))
        throw Error(ErrorKind::InvalidArgument, "rasterizer: more than 2^24 instances");
    width_ = scene.width;
    height_ = scene.height;
    std::copy(scene.background, scene.background + 4, background_);
    scene.effects.validate();
    effects_ = scene.effects;
    if (effects_.any() && !shade_fx_()) {
        // Scenes with effects shade with the NOC_EFFECTS build, made here, outside the frames.
        try {
            cl::Program fx =
                runtime_->program({"render.cl", "rasterizer.cl"}, options_ + " -DNOC_EFFECTS=1");
            shade_fx_ = cl::Kernel(fx, shape_ == ShadeShape::Span ? "shade_span" : "shade");
        } catch (const cl::Error& e) {
            rethrow_cl(e, "creating the shading kernel with effects");
        }
    }
    tiles_x_ = static_cast<std::uint32_t>((width_ + kRasterTile - 1) / kRasterTile);
    tiles_y_ = static_cast<std::uint32_t>((height_ + kRasterTile - 1) / kRasterTile);
    instances_ = static_cast<std::uint32_t>(scene.instances.size());
    std::size_t n = std::max<std::size_t>(instances_, 1);
    std::vector<cl_float4> g0(n), g1(n), col(n);
    std::vector<cl_uint> slot(n, 0);
    std::uint64_t pairs = 0;
    page_ = slots.empty() ? 0 : slots[0].page;
    for (std::uint32_t i = 0; i < instances_; ++i) {
        const GlyphInstance& g = scene.instances[i];
        if (g.texture >= slots.size())
            throw Error(ErrorKind::InvalidArgument,
                        "rasterizer: instance " + std::to_string(i) + " names texture " +
                            std::to_string(g.texture) + " of " + std::to_string(slots.size()));
        if (slots[g.texture].page != page_)
            throw Error(ErrorKind::InvalidArgument,
                        "rasterizer: a scene's textures must share one pool page");
        if (!(g.size > 0) || !std::isfinite(g.x) || !std::isfinite(g.y) ||
            !std::isfinite(g.depth) || !std::isfinite(g.rotation) || g.size > 1e6f)
            throw Error(ErrorKind::InvalidArgument,
                        "rasterizer: instance " + std::to_string(i) +
                            " has a non-finite or non-positive transform");
        float c = std::cos(g.rotation), s = std::sin(g.rotation);
        g0[i] = {{g.x, g.y, 0.5f * g.size, g.depth}};
        g1[i] = {{c, s, 0, 0}};
        col[i] = {{g.color[0], g.color[1], g.color[2], g.color[3]}};
        slot[i] = slots[g.texture].slot;
        // Upper bound of the tiles it can cover (the kernels clip to the screen).
        double e = 0.5 * g.size * (std::fabs(c) + std::fabs(s));
        double span = std::min<double>(2 * e / kRasterTile + 2, std::max(tiles_x_, tiles_y_));
        pairs += static_cast<std::uint64_t>(std::min<double>(span, tiles_x_) *
                                            std::min<double>(span, tiles_y_));
    }
    std::uint32_t tiles = tiles_x_ * tiles_y_;
    try {
        cl::Context ctx = runtime_->context();
        auto up = [&](auto& v) {
            return cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, v.size() * sizeof(v[0]),
                              v.data());
        };
        geo0_ = up(g0);
        geo1_ = up(g1);
        color_ = up(col);
        slot_ = up(slot);
        tile_counts_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, tiles * 4);
        fill_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, tiles * 4);
        tile_offsets_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, (tiles + 1) * 4);
        list_ = cl::Buffer(ctx, CL_MEM_READ_WRITE, std::max<std::uint64_t>(pairs, 1) * 4);
        if (frame_backend_ == FrameBackend::Image)
            frame_image_ = cl::Image2D(ctx, CL_MEM_WRITE_ONLY,
                                       cl::ImageFormat(CL_RGBA, CL_UNORM_INT8), width_, height_);
        else
            frame_buffer_ = cl::Buffer(ctx, CL_MEM_WRITE_ONLY, std::size_t(width_) * height_ * 4);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "uploading a scene of " + std::to_string(instances_) + " instances");
    }
}

RasterTimings Rasterizer::render(const TexturePool& pool, float threshold, float spread) {
    if (pool.backend() != pool_backend_)
        throw Error(ErrorKind::InvalidArgument, "rasterizer: the pool's backend differs");
    RasterTimings t;
    cl::CommandQueue& q = runtime_->queue();
    std::uint32_t tiles = tiles_x_ * tiles_y_;
    auto t0 = std::chrono::steady_clock::now();
    auto round = [](std::size_t n, std::size_t m) { return (n + m - 1) / m * m; };
    try {
        std::vector<cl::Event> bin(4);
        cl::Event shade_ev;
        q.enqueueFillBuffer(tile_counts_, cl_uint(0), 0, tiles * 4);
        q.enqueueFillBuffer(fill_, cl_uint(0), 0, tiles * 4);
        std::size_t ni = round(std::max<std::uint32_t>(instances_, 1), 64);
        set_kernel_args(count_, 0, geo0_, geo1_, instances_, tiles_x_, tiles_y_, tile_counts_);
        q.enqueueNDRangeKernel(count_, cl::NullRange, cl::NDRange(ni), cl::NDRange(64), nullptr,
                               &bin[0]);
        set_kernel_args(scan_, 0, tile_counts_, tiles, tile_offsets_);
        q.enqueueNDRangeKernel(scan_, cl::NullRange, cl::NDRange(1), cl::NDRange(1), nullptr,
                               &bin[1]);
        set_kernel_args(scatter_, 0, geo0_, geo1_, instances_, tiles_x_, tiles_y_, tile_offsets_,
                        fill_, list_);
        q.enqueueNDRangeKernel(scatter_, cl::NullRange, cl::NDRange(ni), cl::NDRange(64), nullptr,
                               &bin[2]);
        set_kernel_args(sort_, 0, geo0_, tile_offsets_, tiles, list_);
        q.enqueueNDRangeKernel(sort_, cl::NullRange, cl::NDRange(round(tiles, 16)), cl::NDRange(16),
                               nullptr, &bin[3]);
        cl::Kernel& shade = effects_.any() ? shade_fx_ : shade_;
        float bg_a = background_[3];
        cl_float4 bg = {
            {background_[0] * bg_a, background_[1] * bg_a, background_[2] * bg_a, bg_a}};
        const EffectStyle& fx = effects_;
        auto f4 = [](const float* c) { return cl_float4{{c[0], c[1], c[2], c[3]}}; };
        // Arguments 7 (pool page) and 19 (frame) depend on the backends.
        set_kernel_args(shade, 0, list_, tile_offsets_, tiles_x_, geo0_, geo1_, color_, slot_);
        if (pool_backend_ == PoolBackend::Image)
            shade.setArg(7, pool.image_page(page_));
        else
            shade.setArg(7, pool.buffer_page(page_));
        set_kernel_args(
            shade, 8, static_cast<cl_uint>(pool.size()), threshold, spread, bg, f4(fx.shadow_color),
            f4(fx.glow_color), f4(fx.outline_color),
            cl_float4{{fx.outline_width, fx.glow_radius, fx.shadow_offset[0], fx.shadow_offset[1]}},
            fx.shadow_softness, static_cast<cl_uint>(width_), static_cast<cl_uint>(height_));
        if (frame_backend_ == FrameBackend::Image)
            shade.setArg(19, frame_image_);
        else
            shade.setArg(19, frame_buffer_);
        if (shape_ == ShadeShape::Span)
            q.enqueueNDRangeKernel(shade, cl::NullRange,
                                   cl::NDRange(round((width_ + 15) / 16, 2), round(height_, 8)),
                                   cl::NDRange(2, 8), nullptr, &shade_ev);
        else
            q.enqueueNDRangeKernel(shade, cl::NullRange,
                                   cl::NDRange(round(width_, kRasterTile), round(height_, 8)),
                                   cl::NDRange(kRasterTile, 8), nullptr, &shade_ev);
        shade_ev.wait();
        auto ns = [](const cl::Event& e) {
            return 1e-9 * double(e.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                 e.getProfilingInfo<CL_PROFILING_COMMAND_START>());
        };
        for (const cl::Event& e : bin)
            t.bin_s += ns(e);
        t.shade_s = ns(shade_ev);
        cl_uint total = 0;
        q.enqueueReadBuffer(tile_offsets_, CL_TRUE, tiles * 4, 4, &total);
        t.pairs = total;
    } catch (const cl::Error& e) {
        rethrow_cl(e, "rendering a frame of " + std::to_string(instances_) + " instances");
    }
    t.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return t;
}

std::vector<std::uint32_t> Rasterizer::read_frame() {
    std::vector<std::uint32_t> out(std::size_t(width_) * height_);
    try {
        if (frame_backend_ == FrameBackend::Image) {
            cl::array<cl::size_type, 3> origin{0, 0, 0},
                region{cl::size_type(width_), cl::size_type(height_), 1};
            runtime_->queue().enqueueReadImage(frame_image_, CL_TRUE, origin, region, 0, 0,
                                               out.data());
        } else {
            runtime_->queue().enqueueReadBuffer(frame_buffer_, CL_TRUE, 0, out.size() * 4,
                                                out.data());
        }
    } catch (const cl::Error& e) {
        rethrow_cl(e, "reading the frame");
    }
    return out;
}

std::vector<std::uint32_t> render_scene_reference(const Scene& sc,
                                                  const std::vector<std::vector<float>>& textures,
                                                  int size, float threshold, float spread) {
    std::vector<std::uint32_t> order(sc.instances.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        float da = sc.instances[a].depth, db = sc.instances[b].depth;
        return da > db || (da == db && a < b);
    });
    auto sample = [&](const std::vector<float>& tex, double u, double v) {
        return bilinear_reference(tex.data(), size, u * size - 0.5, v * size - 0.5);
    };
    const EffectStyle& fx = sc.effects;
    fx.validate();
    std::vector<std::uint32_t> out(std::size_t(sc.width) * sc.height);
    for (int y = 0; y < sc.height; ++y)
        for (int x = 0; x < sc.width; ++x) {
            double a0 = sc.background[3];
            double c[4] = {sc.background[0] * a0, sc.background[1] * a0, sc.background[2] * a0, a0};
            for (std::uint32_t i : order) {
                const GlyphInstance& g = sc.instances[i];
                double dx = x + 0.5 - g.x, dy = y + 0.5 - g.y;
                double cs = std::cos(g.rotation), sn = std::sin(g.rotation);
                double u = (cs * dx + sn * dy) / g.size + 0.5,
                       v = (-sn * dx + cs * dy) / g.size + 0.5;
                if (u < 0 || u >= 1 || v < 0 || v >= 1) continue;
                const std::vector<float>& tex = textures.at(g.texture);
                double sdf = sample(tex, u, v);
                double k = double(g.size) / size;
                double o = std::clamp((sdf - threshold) * 2 * spread * k + 0.5, 0.0, 1.0);
                // The instance's layers back to front, then the result over the frame (with no
                // effects the fill alone: the same arithmetic as one "over").
                double acc[4] = {0, 0, 0, 0};
                auto over = [&](const float* col, double op) {
                    double a = col[3] * op;
                    for (int ch = 0; ch < 3; ++ch)
                        acc[ch] = col[ch] * a + (1 - a) * acc[ch];
                    acc[3] = a + (1 - a) * acc[3];
                };
                double d = (sdf - threshold) * 2 * spread; // texels, positive inside
                // Effect sizes are output pixels: this instance's texels, clamped to the SDF.
                double w = std::min(fx.outline_width / k, 3.0),
                       rg = std::min(fx.glow_radius / k, 3.5),
                       sx = std::clamp(fx.shadow_offset[0] / k, -4.0, 4.0),
                       sy = std::clamp(fx.shadow_offset[1] / k, -4.0, 4.0),
                       ramp = std::max(std::min(fx.shadow_softness / k, 3.0), 1 / k);
                if (fx.shadow_color[3] > 0) {
                    double ds =
                        (sample(tex, u - sx / size, v - sy / size) - threshold) * 2 * spread;
                    over(fx.shadow_color, std::clamp(ds / ramp + 0.5, 0.0, 1.0));
                }
                if (rg > 0) {
                    double gl = std::clamp(1 + d / rg, 0.0, 1.0);
                    over(fx.glow_color, gl * gl);
                }
                if (w > 0) over(fx.outline_color, std::clamp((d + w) * k + 0.5, 0.0, 1.0));
                over(g.color, o);
                for (int ch = 0; ch < 4; ++ch)
                    c[ch] = acc[ch] + (1 - acc[3]) * c[ch];
            }
            std::uint32_t px = 0;
            for (int ch = 0; ch < 4; ++ch)
                px |= static_cast<std::uint32_t>(std::lround(std::clamp(c[ch], 0.0, 1.0) * 255))
                      << (8 * ch);
            out[std::size_t(y) * sc.width + x] = px;
        }
    return out;
}

} // namespace noc

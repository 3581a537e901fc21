#include "noc/render/rasterizer.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/style/style_codegen.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>

namespace noc {

FrameBackend default_frame_backend(const DeviceInfo& d) {
    return launch_params(d).frame_images && d.image_support ? FrameBackend::Image
                                                            : FrameBackend::Buffer;
}

ShadeShape default_shade_shape(const DeviceInfo& d, PoolBackend pool, FrameBackend frame) {
    return launch_params(d).shade_spans && pool == PoolBackend::Buffer &&
                   frame == FrameBackend::Buffer
               ? ShadeShape::Span
               : ShadeShape::Pixel;
}

Rasterizer::Rasterizer(Runtime& rt, PoolBackend pool_backend, FrameBackend frame_backend)
    : Rasterizer(rt, pool_backend, frame_backend,
                 default_shade_shape(rt.info(), pool_backend, frame_backend)) {}

Rasterizer::Rasterizer(Runtime& rt, PoolBackend pool_backend, FrameBackend frame_backend,
                       ShadeShape shape)
    : runtime_(&rt), pool_backend_(pool_backend), frame_backend_(frame_backend), shape_(shape),
      params_(&launch_params(rt.info())) {
    if (shape == ShadeShape::Span &&
        (pool_backend != PoolBackend::Buffer || frame_backend != FrameBackend::Buffer))
        throw Error(ErrorKind::InvalidArgument,
                    "rasterizer: the span shading shape needs the buffer pool and buffer frame");
    options_ = std::string("-DNOC_POOL_IMAGE=") + (pool_backend == PoolBackend::Image ? "1" : "0") +
               " -DNOC_FRAME_IMAGE=" + (frame_backend == FrameBackend::Image ? "1" : "0");
    cl::Program prog =
        build_program(rt, {"render/render_path.cl", "render/rasterizer.cl"}, options_);
    count_ = Kernel(rt, prog, "bin_count");
    scan_ = Kernel(rt, prog, "scan_tiles");
    scatter_ = Kernel(rt, prog, "bin_scatter");
    sort_ = Kernel(rt, prog, "sort_tiles");
    shade_ = Kernel(rt, prog, shape == ShadeShape::Span ? "shade_span" : "shade");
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
    effects_ = scene.effects.any();
    styled_ = !scene.styles.empty();
    if (styled_ && effects_)
        throw Error(ErrorKind::InvalidArgument,
                    "rasterizer: a scene has style graphs or the fixed effects, not both");
    std::vector<float> style_data;
    if (styled_) {
        // The graphs' code, built here, outside the frames (the runtime caches it by its text);
        // the kernel is kept for the next scene of the same graphs (a text renderer's frames).
        std::string src = style_program_source(scene.styles, scene.margin);
        style_data = style_program_data(scene.styles);
        if (src != style_source_ || !shade_style_) {
            cl::Program prog = build_program(
                *runtime_, {"render/render_path.cl", "render/rasterizer.cl"},
                options_ + " -DNOC_STYLED=1", {{"style graphs (generated)", src.c_str()}});
            shade_style_ =
                Kernel(*runtime_, prog, shape_ == ShadeShape::Span ? "shade_span" : "shade");
            style_source_ = std::move(src);
        }
    }
    if (effects_ && !shade_fx_) {
        // Scenes with effects shade with the NOC_EFFECTS build, made here, outside the frames.
        cl::Program fx = build_program(*runtime_, {"render/render_path.cl", "render/rasterizer.cl"},
                                       options_ + " -DNOC_EFFECTS=1");
        shade_fx_ = Kernel(*runtime_, fx, shape_ == ShadeShape::Span ? "shade_span" : "shade");
    }
    tiles_x_ = static_cast<std::uint32_t>((width_ + kRasterTile - 1) / kRasterTile);
    tiles_y_ = static_cast<std::uint32_t>((height_ + kRasterTile - 1) / kRasterTile);
    instances_ = static_cast<std::uint32_t>(scene.instances.size());
    std::size_t n = std::max<std::size_t>(instances_, 1);
    std::vector<cl_float4> g0(n), g1(n), col(n);
    std::vector<cl_uint> slot(n, 0);
    std::uint64_t pairs = 0;
    // The pool pages the scene samples, in order of first use, become the shading kernel's page
    // arguments; each instance's word names its page among them and its slot.
    pages_.clear();
    std::vector<int> page_arg;
    for (std::uint32_t i = 0; i < instances_; ++i) {
        const GlyphInstance& g = scene.instances[i];
        if (styled_ && g.style >= scene.styles.size())
            throw Error(ErrorKind::InvalidArgument,
                        "rasterizer: instance " + std::to_string(i) + " names style " +
                            std::to_string(g.style) + " of " + std::to_string(scene.styles.size()));
        if (styled_ && !(g.em_texels > 0 && g.em_texels < 1e6f))
            throw Error(ErrorKind::InvalidArgument, "rasterizer: instance " + std::to_string(i) +
                                                        " has no positive texels per em");
        if (g.texture >= slots.size())
            throw Error(ErrorKind::InvalidArgument,
                        "rasterizer: instance " + std::to_string(i) + " names texture " +
                            std::to_string(g.texture) + " of " + std::to_string(slots.size()));
        const PoolSlot& ps = slots[g.texture];
        if (ps.slot >= (1u << NOC_FRAME_PAGE_SHIFT) || ps.page >= (1u << 20))
            throw Error(ErrorKind::InvalidArgument, "rasterizer: a pool slot out of range");
        if (ps.page >= page_arg.size()) page_arg.resize(ps.page + 1, -1);
        if (page_arg[ps.page] < 0) {
            if (pages_.size() == kFramePages)
                throw Error(ErrorKind::InvalidArgument,
                            "rasterizer: the scene samples more than " +
                                std::to_string(kFramePages) +
                                " texture pool pages; use fewer different glyphs per frame");
            page_arg[ps.page] = static_cast<int>(pages_.size());
            pages_.push_back(ps.page);
        }
        slot[i] = static_cast<cl_uint>(page_arg[ps.page]) << NOC_FRAME_PAGE_SHIFT | ps.slot;
    }
    for (std::uint32_t i = 0; i < instances_; ++i) {
        const GlyphInstance& g = scene.instances[i];
        if (!(g.size > 0) || !std::isfinite(g.x) || !std::isfinite(g.y) ||
            !std::isfinite(g.depth) || !std::isfinite(g.rotation) || g.size > 1e6f ||
            std::fabs(g.x) > 1e7f || std::fabs(g.y) > 1e7f)
            throw Error(ErrorKind::InvalidArgument,
                        "rasterizer: instance " + std::to_string(i) +
                            " has a non-finite, non-positive or far out-of-frame transform");
        float c = std::cos(g.rotation), s = std::sin(g.rotation);
        g0[i] = {{g.x, g.y, 0.5f * g.size, g.depth}};
        g1[i] = {{c, s, static_cast<float>(g.style), g.em_texels}};
        col[i] = {{g.color[0], g.color[1], g.color[2], g.color[3]}};
        // Upper bound of the tiles it can cover (the kernels clip to the screen).
        double e = 0.5 * g.size * (std::fabs(c) + std::fabs(s));
        double span = std::min<double>(2 * e / kRasterTile + 2, std::max(tiles_x_, tiles_y_));
        pairs += static_cast<std::uint64_t>(std::min<double>(span, tiles_x_) *
                                            std::min<double>(span, tiles_y_));
    }
    const std::uint32_t tiles = tiles_x_ * tiles_y_;
    // The tile lists hold 32-bit offsets; 2^28 entries (1 GiB) is far past any real scene.
    if (pairs > (std::uint64_t{1} << 28))
        throw Error(ErrorKind::InvalidArgument,
                    "rasterizer: the scene's " + std::to_string(instances_) + " instances cover " +
                        std::to_string(pairs) +
                        " screen tiles in all, more than 2^28: use fewer or smaller instances");
    Runtime& rt = *runtime_;
    const std::string what = "a scene of " + std::to_string(instances_) + " instances";
    geo0_ = upload(rt, g0, what);
    geo1_ = upload(rt, g1, what);
    color_ = upload(rt, col, what);
    slot_ = upload(rt, slot, what);
    if (styled_) {
        fx_ = upload(rt, style_data, "the style graphs' images");
    } else {
        NocEffectParams fx = scene.effects.to_params();
        fx_ = upload_bytes(rt, &fx, sizeof fx, "the scene's effects");
    }
    tile_counts_ = device_buffer(rt, tiles * 4, what);
    tile_fill_ = device_buffer(rt, tiles * 4, what);
    tile_offsets_ = device_buffer(rt, (tiles + 1) * 4, what);
    list_ = device_buffer(rt, std::max<std::uint64_t>(pairs, 1) * 4, what);
    if (frame_backend_ == FrameBackend::Image)
        frame_image_ = device_image2d(rt, cl::ImageFormat(CL_RGBA, CL_UNORM_INT8), width_, height_,
                                      "the frame", Access::WriteOnly);
    else
        frame_buffer_ =
            device_buffer(rt, std::size_t(width_) * height_ * 4, "the frame", Access::WriteOnly);
}

double Rasterizer::bin() {
    Runtime& rt = *runtime_;
    const LaunchParams& lp = *params_;
    const std::uint32_t tiles = tiles_x_ * tiles_y_;
    fill_zero(rt, tile_counts_, tiles * 4, "the tile counts");
    fill_zero(rt, tile_fill_, tiles * 4, "the tile counts");
    const cl::NDRange ni(std::max<std::uint32_t>(instances_, 1));
    const LaunchShape counting = count_.shape(ni, cl::NDRange(lp.bin_local));
    const LaunchShape scattering = scatter_.shape(ni, cl::NDRange(lp.bin_local));
    const LaunchShape sorting = sort_.shape(cl::NDRange(tiles), cl::NDRange(lp.sort_local));
    cl::Event ev[4];
    ev[0] = count_.launch(counting.global, counting.local, geo0_, geo1_, instances_, tiles_x_,
                          tiles_y_, tile_counts_);
    // scan_tiles: one work-item by design, a sequential prefix sum over the tiles in order.
    ev[1] = scan_.launch(cl::NDRange(1), cl::NDRange(1), tile_counts_, tiles, tile_offsets_);
    ev[2] = scatter_.launch(scattering.global, scattering.local, geo0_, geo1_, instances_, tiles_x_,
                            tiles_y_, tile_offsets_, tile_fill_, list_);
    ev[3] = sort_.launch(sorting.global, sorting.local, geo0_, tile_offsets_, tiles, list_);
    double s = 0;
    for (const cl::Event& e : ev)
        s += event_seconds(e);
    return s;
}

RasterBins Rasterizer::bins() const {
    RasterBins b{list_, tile_offsets_, geo0_, geo1_, color_, slot_, fx_};
    b.tiles_x = tiles_x_;
    b.width = width_;
    b.height = height_;
    b.instances = instances_;
    b.effects = effects_;
    std::copy(background_, background_ + 4, b.background);
    return b;
}

RasterTimings Rasterizer::render(const TexturePool& pool, float threshold, float spread) {
    if (pool.backend() != pool_backend_)
        throw Error(ErrorKind::InvalidArgument, "rasterizer: the pool's backend differs");
    Runtime& rt = *runtime_;
    const LaunchParams& lp = *params_;
    RasterTimings t;
    const std::uint32_t tiles = tiles_x_ * tiles_y_;
    auto t0 = std::chrono::steady_clock::now();
    t.bin_s = bin();
    Kernel& shade = styled_ ? shade_style_ : effects_ ? shade_fx_ : shade_;
    const NocRasterFrame fr = raster_frame(background_, tiles_x_, width_, height_,
                                           static_cast<cl_uint>(pool.size()), threshold, spread);
    const LaunchShape sh =
        shape_ == ShadeShape::Span
            ? shade.shape(cl::NDRange((width_ + NOC_SPAN - 1) / NOC_SPAN, height_),
                          cl::NDRange(lp.span_local_x, lp.shade_local_y))
            : shade.shape(cl::NDRange(width_, height_),
                          cl::NDRange(lp.shade_local_x, lp.shade_local_y));
    const cl::NDRange &global = sh.global, &local = sh.local;
    for (std::uint32_t p : pages_)
        if (p >= pool.pages())
            throw Error(ErrorKind::InvalidArgument, "rasterizer: the scene names pool page " +
                                                        std::to_string(p) + " of " +
                                                        std::to_string(pool.pages()));
    // Page argument j is the scene's j-th page; unused arguments repeat the first.
    auto page = [&](std::size_t j) {
        return pages_.empty() ? 0u : pages_[std::min(j, pages_.size() - 1)];
    };
    auto launch_shade = [&](auto get_page, const auto& frame) {
        return shade.launch(global, local, list_, tile_offsets_, geo0_, geo1_, color_, slot_,
                            get_page(0), get_page(1), get_page(2), get_page(3), get_page(4),
                            get_page(5), get_page(6), get_page(7), fx_, fr, frame);
    };
    auto image_page = [&](std::size_t j) -> const cl::Image2DArray& {
        return pool.image_page(page(j));
    };
    auto buffer_page = [&](std::size_t j) -> const cl::Buffer& {
        return pool.buffer_page(page(j));
    };
    cl::Event shade_ev;
    bool pool_images = pool_backend_ == PoolBackend::Image;
    bool frame_images = frame_backend_ == FrameBackend::Image;
    if (pool.pages() == 0)
        throw Error(ErrorKind::InvalidArgument, "rasterizer: the texture pool has no page");
    if (pool_images && frame_images)
        shade_ev = launch_shade(image_page, frame_image_);
    else if (pool_images)
        shade_ev = launch_shade(image_page, frame_buffer_);
    else if (frame_images)
        shade_ev = launch_shade(buffer_page, frame_image_);
    else
        shade_ev = launch_shade(buffer_page, frame_buffer_);
    t.shade_s = event_seconds(shade_ev);
    cl_uint total = 0;
    download_bytes(rt, tile_offsets_, tiles * 4, 4, &total, "the binned pair count");
    t.pairs = total;
    t.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return t;
}

std::vector<std::uint32_t> Rasterizer::read_frame() {
    std::vector<std::uint32_t> out;
    try {
        out.resize(std::size_t(width_) * height_);
    } catch (const std::bad_alloc&) {
        throw Error(ErrorKind::InvalidArgument, "out of memory allocating a " +
                                                    std::to_string(width_) + "x" +
                                                    std::to_string(height_) + " frame");
    }
    if (frame_backend_ == FrameBackend::Image)
        read_image_layer(*runtime_, frame_image_, 0, width_, height_, out.data(), "the frame");
    else
        download_bytes(*runtime_, frame_buffer_, 0, out.size() * 4, out.data(), "the frame");
    return out;
}

} // namespace noc

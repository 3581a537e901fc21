#include "noc/baseline/gaussian_scene.hpp"

#include "noc/baseline/gaussian_reference.hpp"
#include "noc/render/rasterizer.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/launch_params.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace noc {

namespace {

constexpr std::size_t kMaxSplats = 1u << 26;    // prepared splats of all glyphs (2 GiB)
constexpr std::uint64_t kMaxEntries = 1u << 28; // cell-list entries (1 GiB of indices)

// Every glyph's cell lists: offsets[g * cells² + c] .. offsets[... + 1] in `list` hold the
// global indices (g * count + i) of the splats whose 3-sigma box touches cell c, in index
// order. Built on the host, in double, from the parameters as gaussian_prepare reads them.
// Once per glyph, not per frame: an instance is a rigid copy of its glyph's square, so the
// splats that can reach a point of the square are the same in every instance and frame; the
// frame still evaluates every splat at every pixel it covers.
void bin_splats(const GaussianModels& m, int cells, std::vector<cl_uint>& offsets,
                std::vector<cl_uint>& list) {
    const int n = m.config.count, P = kGaussianParams;
    const double lo = gaussian_log_min_scale(m.config), hi = gaussian_log_max_scale(m.config);
    const double k = double(cells) / m.size; // cells per texel
    const std::size_t per_glyph = std::size_t(cells) * cells;
    // A splat's cell range, empty (x1 < x0) when its box misses the square. The box is a hair
    // wider than the support, so float rounding in the kernel cannot reach past it.
    struct Range {
        int x0, y0, x1, y1;
    };
    auto range = [&](const float* p) {
        double lx = std::clamp(double(p[2]), lo, hi), ly = std::clamp(double(p[3]), lo, hi);
        double c = std::cos(p[4]), s = std::sin(p[4]), sx = std::exp(lx), sy = std::exp(ly);
        double ex = kGaussianCutoff * std::hypot(sx * c, sy * s) * 1.001 + 1e-3;
        double ey = kGaussianCutoff * std::hypot(sx * s, sy * c) * 1.001 + 1e-3;
        auto cell = [&](double t) { return std::floor(t * k); };
        double x0 = cell(p[0] - ex), x1 = cell(p[0] + ex), y0 = cell(p[1] - ey),
               y1 = cell(p[1] + ey);
        Range r{0, 0, -1, -1};
        if (x1 < 0 || y1 < 0 || x0 > cells - 1 || y0 > cells - 1) return r;
        // Points on the square's far edge (u * size rounding to size) use the last cell.
        r = {int(std::max(x0, 0.0)), int(std::max(y0, 0.0)), int(std::min(x1, cells - 1.0)),
             int(std::min(y1, cells - 1.0))};
        return r;
    };
    std::vector<cl_uint> counts(m.glyphs * per_glyph, 0);
    std::uint64_t total = 0;
    for (std::uint32_t g = 0; g < m.glyphs; ++g)
        for (int i = 0; i < n; ++i) {
            Range r = range(&m.params[(std::size_t(g) * n + i) * P]);
            for (int y = r.y0; y <= r.y1; ++y)
                for (int x = r.x0; x <= r.x1; ++x)
                    ++counts[g * per_glyph + std::size_t(y) * cells + x];
            if (r.x1 >= r.x0 && r.y1 >= r.y0)
                total += std::uint64_t(r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1);
        }
    if (total > kMaxEntries)
        throw Error(ErrorKind::InvalidArgument,
                    "gaussian scene: the glyphs' cell lists hold " + std::to_string(total) +
                        " entries, more than 2^28; use fewer cells, glyphs or splats");
    offsets.assign(counts.size() + 1, 0);
    for (std::size_t c = 0; c < counts.size(); ++c)
        offsets[c + 1] = offsets[c] + counts[c];
    list.assign(std::max<std::uint64_t>(total, 1), 0);
    std::vector<cl_uint> fill(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t g = 0; g < m.glyphs; ++g)
        for (int i = 0; i < n; ++i) {
            Range r = range(&m.params[(std::size_t(g) * n + i) * P]);
            for (int y = r.y0; y <= r.y1; ++y)
                for (int x = r.x0; x <= r.x1; ++x)
                    list[fill[g * per_glyph + std::size_t(y) * cells + x]++] =
                        static_cast<cl_uint>(std::size_t(g) * n + i);
        }
}

} // namespace

struct GaussianSceneRenderer::Impl {
    Runtime* rt;
    std::uint32_t glyphs;
    int size, cells;
    const LaunchParams* lp;
    Rasterizer raster;
    Kernel shade;
    cl::Buffer sgeo0, sgeo1, cell_offsets, cell_list, frame;
    std::vector<PoolSlot> slots; // glyph t in "slot" t of page 0: the slot word is the glyph
    std::uint64_t entries = 0;
    bool has_scene = false, rendered = false;
    int width = 0, height = 0;

    Impl(Runtime& r, const GaussianModels& m, int c)
        : rt(&r), glyphs(m.glyphs), size(m.size), cells(c), lp(&launch_params(r.info())),
          // The NOC's binning (per-tile lists, depth-sorted); its own shading goes unused.
          raster(r, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Pixel) {}
};

GaussianSceneRenderer::GaussianSceneRenderer(Runtime& rt, const GaussianModels& models, int cells) {
    models.validate();
    if (cells < 1 || cells > kMaxGaussianSceneCells)
        throw Error(ErrorKind::InvalidArgument, "gaussian scene: cells per side must be 1 to " +
                                                    std::to_string(kMaxGaussianSceneCells));
    if (models.glyphs < 1)
        throw Error(ErrorKind::InvalidArgument, "gaussian scene: the models hold no glyph");
    const std::size_t splats = std::size_t(models.glyphs) * models.config.count;
    if (splats > kMaxSplats)
        throw Error(ErrorKind::InvalidArgument,
                    "gaussian scene: " + std::to_string(splats) + " splats exceed 2^26");
    if (std::uint64_t(models.glyphs) * cells * cells >= kMaxEntries)
        throw Error(ErrorKind::InvalidArgument, "gaussian scene: too many glyph cells");
    impl_ = std::make_unique<Impl>(rt, models, cells);
    Impl& im = *impl_;
    cl::Program prog = build_program(
        rt, {"model/smooth_l1.cl", "baseline/gaussian_splat.cl", "baseline/gaussian_scene.cl"},
        models.config.to_defines());
    im.shade = Kernel(rt, prog, "gaussian_scene_shade");
    // The splats' derived form by the training renderer's own pass (its pixel boxes, at an
    // image of size² pixels, go unused), so scene and training render the same splats.
    Kernel prepare(rt, prog, "gaussian_prepare");
    const std::string what = "the Gaussian scene's splats";
    cl::Buffer params = upload(rt, models.params, what);
    im.sgeo0 = device_buffer(rt, splats * sizeof(cl_float4), what);
    im.sgeo1 = device_buffer(rt, splats * sizeof(cl_float4), what);
    cl::Buffer box = device_buffer(rt, splats * sizeof(cl_int4), what);
    const cl_uint n = static_cast<cl_uint>(models.config.count), s = cl_uint(models.size);
    const LaunchShape prep =
        prepare.shape(cl::NDRange(n, models.glyphs), cl::NDRange(im.lp->splat_local, 1));
    prepare.launch(prep.global, prep.local, params, n, static_cast<float>(models.size), s, s,
                   gaussian_log_min_scale(models.config), gaussian_log_max_scale(models.config),
                   im.sgeo0, im.sgeo1, box);
    std::vector<cl_uint> offsets, list;
    bin_splats(models, cells, offsets, list);
    im.entries = offsets.back();
    im.cell_offsets = upload(rt, offsets, "the Gaussian scene's cells");
    im.cell_list = upload(rt, list, "the Gaussian scene's cells");
    im.slots.resize(models.glyphs);
    for (std::uint32_t t = 0; t < models.glyphs; ++t)
        im.slots[t] = PoolSlot{0, t};
    finish(rt, "preparing the Gaussian scene's splats");
}

GaussianSceneRenderer::~GaussianSceneRenderer() = default;

std::uint64_t GaussianSceneRenderer::cell_entries() const {
    return impl_->entries;
}

void GaussianSceneRenderer::set_scene(const Scene& scene) {
    Impl& im = *impl_;
    im.has_scene = im.rendered = false;
    for (std::size_t i = 0; i < scene.instances.size(); ++i)
        if (scene.instances[i].texture >= im.glyphs)
            throw Error(ErrorKind::InvalidArgument, "gaussian scene: instance " +
                                                        std::to_string(i) + " names glyph " +
                                                        std::to_string(scene.instances[i].texture) +
                                                        " of " + std::to_string(im.glyphs));
    if (scene.effects.any())
        throw Error(ErrorKind::InvalidArgument,
                    "gaussian scene: effects are not drawn by this baseline; clear them");
    im.raster.set_scene(scene, im.slots); // checks frame size and transforms
    if (scene.width != im.width || scene.height != im.height || !im.frame()) {
        im.frame = device_buffer(*im.rt, std::size_t(scene.width) * scene.height * 4, "the frame",
                                 Access::WriteOnly);
        im.width = scene.width;
        im.height = scene.height;
    }
    im.has_scene = true;
}

RasterTimings GaussianSceneRenderer::render() {
    Impl& im = *impl_;
    if (!im.has_scene)
        throw Error(ErrorKind::InvalidArgument, "gaussian scene: render() before set_scene()");
    Runtime& rt = *im.rt;
    RasterTimings t;
    auto t0 = std::chrono::steady_clock::now();
    t.bin_s = im.raster.bin();
    RasterBins b = im.raster.bins();
    NocRasterFrame fr = raster_frame(b, cl_uint(im.size), 0.0f, 0.0f);
    fr.glyphs = cl_uint(im.glyphs);
    fr.cells = cl_uint(im.cells);
    // Explicit work-group shape (the rasterizer's pixel shape): PoCL's own choice can overflow
    // its stacks.
    const LaunchShape sh = im.shade.shape(cl::NDRange(std::size_t(b.width), std::size_t(b.height)),
                                          cl::NDRange(im.lp->shade_local_x, im.lp->shade_local_y));
    cl::Event ev =
        im.shade.launch(sh.global, sh.local, b.list, b.tile_offsets, b.geo0, b.geo1, b.color,
                        b.slot, im.sgeo0, im.sgeo1, im.cell_offsets, im.cell_list, fr, im.frame);
    t.shade_s = event_seconds(ev);
    const std::size_t tiles =
        std::size_t(b.tiles_x) * ((std::size_t(b.height) + kRasterTile - 1) / kRasterTile);
    cl_uint pairs = 0;
    download_bytes(rt, b.tile_offsets, tiles * 4, 4, &pairs, "the binned pair count");
    t.pairs = pairs;
    t.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    im.rendered = true;
    return t;
}

std::vector<std::uint32_t> GaussianSceneRenderer::read_frame() {
    Impl& im = *impl_;
    if (!im.rendered)
        throw Error(ErrorKind::InvalidArgument, "gaussian scene: read_frame() before render()");
    std::vector<std::uint32_t> out(std::size_t(im.width) * im.height);
    download_bytes(*im.rt, im.frame, 0, out.size() * 4, out.data(), "the frame");
    return out;
}

} // namespace noc

#include "noc/baseline/gaussian_render.hpp"

#include "noc/baseline/gaussian_device.hpp"
#include "noc/baseline/gaussian_reference.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

namespace {

constexpr std::size_t kMaxList = 1u << 27;   // tile-list entries of one working set
constexpr std::size_t kMaxPixels = 1u << 24; // output floats of one working set

void check_size(int size, int width, int height, const char* what) {
    if (size < 1 || size > kMaxGaussianImageSide || width < 1 || height < 1 ||
        width > kMaxGaussianImageSide || height > kMaxGaussianImageSide)
        throw Error(ErrorKind::InvalidArgument, std::string(what) +
                                                    ": texel square and image sides must be 1 to " +
                                                    std::to_string(kMaxGaussianImageSide));
}

// Tile side: small images have few pixels per splat, so smaller tiles keep the lists short.
cl_uint tile_side(int width, int height) {
    return std::max(width, height) <= 128 ? 8u : 16u;
}

// The most tiles one splat's box can touch along an axis of `pixels` pixels: its support
// spans at most 2 cutoff max_scale texels (plus the box's rounding).
std::size_t span_tiles(const GaussianConfig& c, int size, int pixels, cl_uint tile) {
    double span = 2 * kGaussianCutoff * c.max_scale * 1.001 * pixels / size + 2;
    std::size_t n = static_cast<std::size_t>(std::ceil(span / tile)) + 1;
    return std::min(n, static_cast<std::size_t>((pixels + tile - 1) / tile));
}

std::size_t list_capacity(const GaussianConfig& c, int size, int width, int height) {
    cl_uint t = tile_side(width, height);
    return std::size_t(c.count) * span_tiles(c, size, width, t) * span_tiles(c, size, height, t);
}

// Glyphs per working set at this image size (at least 1; throws when one glyph is too big).
std::uint32_t glyphs_per_set(const GaussianConfig& c, int size, int width, int height) {
    std::size_t cap = list_capacity(c, size, width, height), pix = std::size_t(width) * height;
    if (cap > kMaxList || pix > kMaxPixels)
        throw Error(ErrorKind::InvalidArgument,
                    "gaussian render: one glyph's tile lists or pixels exceed the working set (" +
                        std::to_string(cap) + " list entries); lower the count or max_scale");
    return static_cast<std::uint32_t>(std::min(kMaxList / cap, kMaxPixels / pix));
}

} // namespace

cl::Program gaussian_program(Runtime& runtime, const GaussianConfig& config) {
    config.validate();
    return build_program(runtime,
                         {"model/smooth_l1.cl", "model/adam.cl", "baseline/gaussian_splat.cl"},
                         config.to_defines());
}

GaussianSplatter::GaussianSplatter(Runtime& rt, const GaussianConfig& config, std::uint32_t glyphs,
                                   int size, int width, int height)
    : rt_(&rt), config_(config), glyphs_(glyphs), size_(size), width_(width), height_(height) {
    config_.validate();
    check_size(size, width, height, "gaussian splatter");
    std::size_t cap = list_capacity(config_, size, width, height);
    if (glyphs < 1 || glyphs > glyphs_per_set(config_, size, width, height))
        throw Error(ErrorKind::InvalidArgument,
                    "gaussian splatter: " + std::to_string(glyphs) +
                        " glyphs do not fit one working set at this size");
    tile_ = tile_side(width, height);
    tiles_x_ = (cl_uint(width) + tile_ - 1) / tile_;
    tiles_ = tiles_x_ * ((cl_uint(height) + tile_ - 1) / tile_);
    capacity_ = static_cast<cl_uint>(cap);
    lmin_ = gaussian_log_min_scale(config_);
    lmax_ = gaussian_log_max_scale(config_);
    program_ = gaussian_program(rt, config_);
    prepare_ = Kernel(rt, program_, "gaussian_prepare");
    count_ = Kernel(rt, program_, "gaussian_bin_count");
    scan_ = Kernel(rt, program_, "gaussian_bin_scan");
    fill_ = Kernel(rt, program_, "gaussian_bin_fill");
    forward_ = Kernel(rt, program_, "gaussian_forward");
    backward_ = Kernel(rt, program_, "gaussian_backward");
    project_ = Kernel(rt, program_, "gaussian_project");
    sum_ = Kernel(rt, program_, "gaussian_loss_sum");
    const std::string what = "the splats of " + std::to_string(glyphs) + " glyphs";
    const std::size_t splats = std::size_t(glyphs) * config_.count;
    geo0_ = device_buffer(rt, splats * sizeof(cl_float4), what);
    geo1_ = device_buffer(rt, splats * sizeof(cl_float4), what);
    box_ = device_buffer(rt, splats * sizeof(cl_int4), what);
    counts_ = device_buffer(rt, std::size_t(glyphs) * tiles_ * sizeof(cl_uint), what);
    offsets_ = device_buffer(rt, std::size_t(glyphs) * (tiles_ + 1) * sizeof(cl_uint), what);
    list_ = device_buffer(rt, std::size_t(glyphs) * capacity_ * sizeof(cl_uint), what);
    out_ = device_buffer(rt, std::size_t(glyphs) * pixels() * sizeof(float), what);
    loss_ = device_buffer(rt, std::size_t(glyphs) * pixels() * sizeof(float), what);
}

void GaussianSplatter::bin(const cl::Buffer& params) {
    const cl_uint n = static_cast<cl_uint>(config_.count);
    const float s = static_cast<float>(size_);
    // Local sizes (the launch table's) that do not depend on the glyph count, so that no
    // glyph's arithmetic does; every work-item's result is its own whatever the group.
    const LaunchParams& lp = launch_params(rt_->info());
    const LaunchShape prep =
        prepare_.shape(cl::NDRange(n, glyphs_), cl::NDRange(lp.splat_local, 1));
    prepare_.launch(prep.global, prep.local, params, n, s, cl_uint(width_), cl_uint(height_), lmin_,
                    lmax_, geo0_, geo1_, box_);
    const LaunchShape counting =
        count_.shape(cl::NDRange(tiles_, glyphs_), cl::NDRange(lp.splat_tile_local, 1));
    count_.launch(counting.global, counting.local, box_, n, tile_, tiles_x_, tiles_, counts_);
    const LaunchShape scan = scan_.shape(cl::NDRange(glyphs_), cl::NDRange(lp.splat_glyph_local));
    scan_.launch(scan.global, scan.local, counts_, tiles_, cl_uint(glyphs_), capacity_, offsets_);
    const LaunchShape filling =
        fill_.shape(cl::NDRange(tiles_, glyphs_), cl::NDRange(lp.splat_tile_local, 1));
    fill_.launch(filling.global, filling.local, box_, n, tile_, tiles_x_, tiles_, capacity_,
                 offsets_, list_);
}

namespace {
// gaussian_forward over (pixels, glyphs) in the launch table's work-groups.
LaunchShape pixel_shape(const Runtime& rt, const Kernel& forward, int w, int h,
                        std::uint32_t glyphs) {
    const LaunchParams& lp = launch_params(rt.info());
    return forward.shape(cl::NDRange(std::size_t(w), std::size_t(h), glyphs),
                         cl::NDRange(lp.splat_pixel_local_x, lp.splat_pixel_local_y, 1));
}
} // namespace

NocSplatForward GaussianSplatter::forward_scalars(cl_uint mode, float beta) const {
    NocSplatForward sf{};
    sf.count = cl_uint(config_.count);
    sf.width = cl_uint(width_);
    sf.height = cl_uint(height_);
    sf.tile = tile_;
    sf.tiles_x = tiles_x_;
    sf.tiles = tiles_;
    sf.capacity = capacity_;
    sf.mode = mode;
    sf.size = static_cast<float>(size_);
    sf.beta = beta;
    return sf;
}

void GaussianSplatter::render() {
    const LaunchShape px = pixel_shape(*rt_, forward_, width_, height_, glyphs_);
    forward_.launch(px.global, px.local, list_, offsets_, geo0_, geo1_, box_,
                    forward_scalars(0, 1.0f), out_, out_, loss_);
}

void GaussianSplatter::loss_and_gradients(const cl::Buffer& params, const cl::Buffer& targets,
                                          float beta, const cl::Buffer& grads) {
    const cl_uint n = static_cast<cl_uint>(config_.count);
    const float s = static_cast<float>(size_);
    const LaunchShape px = pixel_shape(*rt_, forward_, width_, height_, glyphs_);
    forward_.launch(px.global, px.local, list_, offsets_, geo0_, geo1_, box_,
                    forward_scalars(1, beta), targets, out_, loss_);
    const LaunchShape back = backward_.shape(
        cl::NDRange(n, glyphs_), cl::NDRange(launch_params(rt_->info()).splat_local, 1));
    backward_.launch(back.global, back.local, params, geo0_, geo1_, box_, n, s, cl_uint(width_),
                     cl_uint(height_), lmin_, lmax_, out_, grads);
}

void GaussianSplatter::loss_sums(const cl::Buffer& sums) {
    const LaunchShape sh =
        sum_.shape(cl::NDRange(glyphs_), cl::NDRange(launch_params(rt_->info()).splat_glyph_local));
    sum_.launch(sh.global, sh.local, loss_, cl_uint(pixels()), cl_uint(glyphs_), sums);
}

void GaussianSplatter::project(const cl::Buffer& params) {
    const std::size_t n = std::size_t(glyphs_) * config_.total_params();
    const LaunchShape sh =
        project_.shape(cl::NDRange(n), cl::NDRange(launch_params(rt_->info()).splat_local));
    project_.launch(sh.global, sh.local, params, cl_uint(n), static_cast<float>(size_), lmin_,
                    lmax_);
}

void GaussianModels::validate() const {
    config.validate();
    check_size(size, 1, 1, "gaussian models");
    if (glyphs > 1000000)
        throw Error(ErrorKind::InvalidArgument, "gaussian models: too many glyphs");
    if (params.size() != std::size_t(glyphs) * config.total_params())
        throw Error(ErrorKind::InvalidArgument,
                    "gaussian models: " + std::to_string(params.size()) +
                        " parameters do not fit " + std::to_string(glyphs) + " glyphs of " +
                        std::to_string(config.count) + " Gaussians");
    for (float p : params)
        if (!std::isfinite(p))
            throw Error(ErrorKind::InvalidArgument, "gaussian models: a parameter is not finite");
}

namespace {

// Runs `work(splatter, first glyph, glyphs, params buffer)` over working sets of glyphs.
template <typename F>
void for_each_set(Runtime& rt, const GaussianModels& m, int width, int height, F&& work) {
    const std::uint32_t per = glyphs_per_set(m.config, m.size, width, height);
    const std::size_t pp = m.config.total_params();
    for (std::uint32_t first = 0; first < m.glyphs; first += per) {
        std::uint32_t n = std::min(per, m.glyphs - first);
        GaussianSplatter sp(rt, m.config, n, m.size, width, height);
        cl::Buffer bp = upload_bytes(rt, m.params.data() + first * pp, n * pp * sizeof(float),
                                     "Gaussian parameters");
        sp.bin(bp);
        work(sp, first, n, bp);
    }
}

} // namespace

std::vector<std::vector<float>> render_gaussians(Runtime& rt, const GaussianModels& models,
                                                 int width, int height) {
    models.validate();
    check_size(models.size, width, height, "render_gaussians");
    std::vector<std::vector<float>> out(models.glyphs);
    for_each_set(
        rt, models, width, height,
        [&](GaussianSplatter& sp, std::uint32_t first, std::uint32_t n, const cl::Buffer&) {
            sp.render();
            for (std::uint32_t g = 0; g < n; ++g) {
                out[first + g].resize(sp.pixels());
                download_bytes(rt, sp.output(), g * sp.pixels() * sizeof(float),
                               sp.pixels() * sizeof(float), out[first + g].data(),
                               "the Gaussian renders");
            }
        });
    return out;
}

std::vector<float> gaussian_gradients(Runtime& rt, const GaussianModels& models,
                                      const std::vector<std::vector<float>>& targets, int width,
                                      int height, double beta, std::vector<double>* losses) {
    models.validate();
    check_size(models.size, width, height, "gaussian_gradients");
    const std::size_t pix = std::size_t(width) * height, pp = models.config.total_params();
    if (targets.size() != models.glyphs)
        throw Error(ErrorKind::InvalidArgument, "gaussian_gradients: one target per glyph");
    for (const std::vector<float>& t : targets)
        if (t.size() != pix)
            throw Error(ErrorKind::InvalidArgument, "gaussian_gradients: a target is not W×H");
    if (!(beta > 0)) throw Error(ErrorKind::InvalidArgument, "gaussian_gradients: beta <= 0");
    std::vector<float> grads(models.params.size());
    if (losses) losses->assign(models.glyphs, 0.0);
    for_each_set(
        rt, models, width, height,
        [&](GaussianSplatter& sp, std::uint32_t first, std::uint32_t n, const cl::Buffer& bp) {
            std::vector<float> t(n * pix);
            for (std::uint32_t g = 0; g < n; ++g)
                std::copy(targets[first + g].begin(), targets[first + g].end(),
                          t.begin() + g * pix);
            cl::Buffer bt = upload(rt, t, "Gaussian targets");
            cl::Buffer bg = device_buffer(rt, n * pp * sizeof(float), "Gaussian gradients");
            sp.loss_and_gradients(bp, bt, static_cast<float>(beta), bg);
            download_bytes(rt, bg, 0, n * pp * sizeof(float), grads.data() + first * pp,
                           "Gaussian gradients");
            if (losses) {
                cl::Buffer bs = device_buffer(rt, n * sizeof(float), "Gaussian losses");
                sp.loss_sums(bs);
                std::vector<float> l = download<float>(rt, bs, n, "Gaussian losses");
                for (std::uint32_t g = 0; g < n; ++g)
                    (*losses)[first + g] = l[g];
            }
        });
    return grads;
}

} // namespace noc

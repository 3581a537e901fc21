#include "noc/baseline/gaussian_reference.hpp"

#include "noc/model/model_reference.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/random.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

namespace {

constexpr int P = kGaussianParams;

void check_image(const GaussianConfig& config, std::size_t params, int size, int w, int h) {
    config.validate();
    if (params != config.total_params())
        throw Error(ErrorKind::InvalidArgument, "gaussian twin: parameters do not match the count");
    if (size < 1 || size > kMaxGaussianImageSide || w < 1 || h < 1 || w > kMaxGaussianImageSide ||
        h > kMaxGaussianImageSide)
        throw Error(ErrorKind::InvalidArgument, "gaussian twin: image size out of range");
}

// One splat in its derived form, as the kernel's gaussian_prepare makes it.
struct Splat {
    double mx, my, c, s, isx2, isy2, op;
    bool free_x, free_y; // log scale inside its bounds (the clamp passes the gradient)
    int x0, y0, x1, y1;  // pixel box holding the splat's support (empty when x1 < x0)
};

Splat splat(const GaussianConfig& config, const double* p, int size, int w, int h) {
    const double lo = gaussian_log_min_scale(config), hi = gaussian_log_max_scale(config);
    Splat g;
    double lx = std::clamp(p[2], lo, hi), ly = std::clamp(p[3], lo, hi);
    g.free_x = p[2] >= lo && p[2] <= hi;
    g.free_y = p[3] >= lo && p[3] <= hi;
    g.mx = p[0];
    g.my = p[1];
    g.c = std::cos(p[4]);
    g.s = std::sin(p[4]);
    g.isx2 = std::exp(-2 * lx);
    g.isy2 = std::exp(-2 * ly);
    g.op = 1 / (1 + std::exp(-p[5]));
    double sx = std::exp(lx), sy = std::exp(ly);
    double ex = kGaussianCutoff * std::hypot(sx * g.c, sy * g.s);
    double ey = kGaussianCutoff * std::hypot(sx * g.s, sy * g.c);
    double kx = double(w) / size, ky = double(h) / size;
    // Pixels whose centre lies within the splat's bounding box, one pixel wider each side
    // (the cut-off test decides).
    g.x0 = int(std::max(std::ceil((g.mx - ex) * kx - 0.5) - 1, 0.0));
    g.x1 = int(std::min(std::floor((g.mx + ex) * kx - 0.5) + 1, double(w - 1)));
    g.y0 = int(std::max(std::ceil((size - g.my - ey) * ky - 0.5) - 1, 0.0));
    g.y1 = int(std::min(std::floor((size - g.my + ey) * ky - 0.5) + 1, double(h - 1)));
    return g;
}

struct Alpha {
    double a = 0, u = 0, v = 0, e = 0, gs = 0;
    bool open = false; // below the alpha clamp: the gradient flows
};

const double kCut2 = kGaussianCutoff * kGaussianCutoff;
const double kEc = std::exp(-0.5 * kCut2);

Alpha alpha(const Splat& g, double px, double py) {
    Alpha r;
    double dx = px - g.mx, dy = py - g.my;
    r.u = g.c * dx + g.s * dy;
    r.v = -g.s * dx + g.c * dy;
    double q = r.u * r.u * g.isx2 + r.v * r.v * g.isy2;
    if (q >= kCut2) return r;
    r.e = std::exp(-0.5 * q);
    r.gs = (r.e - kEc) / (1 - kEc);
    double a = g.op * r.gs;
    r.open = a <= kGaussianAlphaMax;
    r.a = std::min(a, kGaussianAlphaMax);
    return r;
}

std::vector<Splat> splats(const GaussianConfig& config, const std::vector<double>& params, int size,
                          int w, int h) {
    std::vector<Splat> out(config.count);
    for (int i = 0; i < config.count; ++i)
        out[i] = splat(config, &params[std::size_t(i) * P], size, w, h);
    return out;
}

// The transmittance prod_i (1 - alpha_i) of every pixel.
std::vector<double> transmittance(const std::vector<Splat>& gs, int size, int w, int h) {
    std::vector<double> t(std::size_t(w) * h, 1.0);
    for (const Splat& g : gs)
        for (int y = g.y0; y <= g.y1; ++y)
            for (int x = g.x0; x <= g.x1; ++x) {
                double px = (x + 0.5) * size / w, py = size - (y + 0.5) * size / h;
                t[std::size_t(y) * w + x] *= 1 - alpha(g, px, py).a;
            }
    return t;
}

} // namespace

float gaussian_log_min_scale(const GaussianConfig& c) {
    return static_cast<float>(std::log(c.min_scale));
}
float gaussian_log_max_scale(const GaussianConfig& c) {
    return static_cast<float>(std::log(c.max_scale));
}

std::vector<double> ref_gaussian_render(const GaussianConfig& config,
                                        const std::vector<double>& params, int size, int width,
                                        int height) {
    check_image(config, params.size(), size, width, height);
    std::vector<double> o =
        transmittance(splats(config, params, size, width, height), size, width, height);
    for (double& v : o)
        v = 1 - v;
    return o;
}

double ref_gaussian_opacity_at(const GaussianConfig& config, const std::vector<double>& params,
                               int size, double x, double y) {
    check_image(config, params.size(), size, 1, 1);
    // A splat reaches at most cutoff * max_scale texels from its mean along either axis: the
    // ones farther off give alpha 0 exactly, so skipping them changes nothing.
    const double reach = kGaussianCutoff * config.max_scale * 1.001;
    double t = 1;
    for (int i = 0; i < config.count; ++i) {
        const double* p = &params[std::size_t(i) * P];
        if (!(std::fabs(x - p[0]) <= reach && std::fabs(y - p[1]) <= reach)) continue;
        t *= 1 - alpha(splat(config, p, size, size, size), x, y).a;
    }
    return 1 - t;
}

double ref_gaussian_loss(const std::vector<double>& image, const std::vector<float>& target,
                         double beta, std::vector<double>* dpixel) {
    if (image.size() != target.size() || image.empty())
        throw Error(ErrorKind::InvalidArgument, "gaussian loss: image and target differ in size");
    const double n = double(image.size());
    double loss = 0;
    if (dpixel) dpixel->assign(image.size(), 0.0);
    for (std::size_t i = 0; i < image.size(); ++i) {
        double g = 0;
        loss += ref_smooth_l1(image[i] - target[i], beta, &g) / n;
        if (dpixel) (*dpixel)[i] = g / n;
    }
    return loss;
}

std::vector<double> ref_gaussian_backward(const GaussianConfig& config,
                                          const std::vector<double>& params, int size, int width,
                                          int height, const std::vector<double>& dpixel) {
    check_image(config, params.size(), size, width, height);
    if (dpixel.size() != std::size_t(width) * height)
        throw Error(ErrorKind::InvalidArgument, "gaussian backward: one gradient per pixel");
    std::vector<Splat> gs = splats(config, params, size, width, height);
    std::vector<double> t = transmittance(gs, size, width, height);
    std::vector<double> grad(params.size(), 0.0);
    for (int i = 0; i < config.count; ++i) {
        const Splat& g = gs[i];
        double* d = &grad[std::size_t(i) * P];
        for (int y = g.y0; y <= g.y1; ++y)
            for (int x = g.x0; x <= g.x1; ++x) {
                double px = (x + 0.5) * size / width, py = size - (y + 0.5) * size / height;
                Alpha a = alpha(g, px, py);
                if (a.a <= 0 || !a.open) continue;
                std::size_t pix = std::size_t(y) * width + x;
                // dO/dalpha = prod_{j != i} (1 - alpha_j) = T / (1 - alpha_i)
                double da = dpixel[pix] * t[pix] / (1 - a.a);
                double dq = da * g.op * (-0.5 * a.e / (1 - kEc));
                double du = 2 * a.u * g.isx2 * dq, dv = 2 * a.v * g.isy2 * dq;
                d[0] += -g.c * du + g.s * dv;
                d[1] += -g.s * du - g.c * dv;
                d[2] += -a.u * du; // d(u² e^{-2 lx})/d lx = -2 u² / sx²
                d[3] += -a.v * dv;
                d[4] += a.v * du - a.u * dv; // du/dθ = v, dv/dθ = -u
                d[5] += da * a.gs * g.op * (1 - g.op);
            }
        if (!g.free_x) d[2] = 0;
        if (!g.free_y) d[3] = 0;
    }
    return grad;
}

void ref_gaussian_project(const GaussianConfig& config, std::vector<float>& params, int size) {
    const float lo = gaussian_log_min_scale(config), hi = gaussian_log_max_scale(config);
    const float s = static_cast<float>(size);
    for (std::size_t i = 0; i < params.size(); ++i) {
        int j = int(i % P);
        if (j < 2)
            params[i] = std::clamp(params[i], -s, 2 * s);
        else if (j < 4)
            params[i] = std::clamp(params[i], lo, hi);
    }
}

std::vector<float> init_gaussians(const GaussianConfig& config, const GaussianSettings& settings,
                                  const std::vector<float>& coverage, int train_size, int size,
                                  std::uint64_t seed) {
    config.validate();
    settings.validate();
    if (train_size < 1 || coverage.size() != std::size_t(train_size) * train_size || size < 1)
        throw Error(ErrorKind::InvalidArgument, "gaussian init: coverage is not train_size²");
    // The coverage's running sum, to draw pixels by coverage.
    std::vector<double> cdf(coverage.size());
    double total = 0;
    for (std::size_t i = 0; i < coverage.size(); ++i)
        cdf[i] = total += std::clamp(double(coverage[i]), 0.0, 1.0);
    const double texel = double(size) / train_size; // a pixel's side in texels
    const double area = total > 0 ? total * texel * texel : double(size) * size;
    const double scale = std::clamp(settings.init_scale * std::sqrt(area / config.count),
                                    config.min_scale, config.max_scale);
    const float ls = static_cast<float>(std::log(scale));
    // An empty glyph (a space) starts with nothing drawn: faint splats that stay faint.
    const double opacity = total > 0 ? settings.init_opacity : 1e-4;
    const float logit = static_cast<float>(std::log(opacity / (1 - opacity)));
    SplitMix64 r(seed);
    std::vector<float> p(config.total_params());
    for (int i = 0; i < config.count; ++i) {
        double x, y;
        if (total > 0) {
            double at = r.uniform() * total;
            std::size_t k = std::upper_bound(cdf.begin(), cdf.end(), at) - cdf.begin();
            k = std::min(k, cdf.size() - 1);
            int px = int(k % train_size), py = int(k / train_size);
            x = (px + r.uniform()) * texel;
            y = size - (py + r.uniform()) * texel;
        } else {
            x = r.uniform() * size;
            y = r.uniform() * size;
        }
        float* g = &p[std::size_t(i) * P];
        g[0] = static_cast<float>(x);
        g[1] = static_cast<float>(y);
        g[2] = ls;
        g[3] = ls;
        g[4] = static_cast<float>(r.uniform() * 3.14159265358979323846);
        g[5] = logit;
    }
    return p;
}

} // namespace noc

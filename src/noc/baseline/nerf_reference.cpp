#include "noc/baseline/nerf_reference.hpp"

#include "noc/model/model_reference.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/kernel_contract.h"
#include "noc/runtime/random.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

namespace {

void check_model(const NerfConfig& c, const std::vector<float>& model) {
    c.validate();
    if (model.size() != c.total_params())
        throw Error(ErrorKind::InvalidArgument,
                    "NeRF-MLP reference: the model holds " + std::to_string(model.size()) +
                        " parameters, the configuration " + std::to_string(c.total_params()));
}

// Layer l's input: its predecessor's output, then the encoding at the skip layer.
std::vector<double> layer_input(const NerfConfig& c, const NerfTrace& t, int l) {
    if (l == 0) return t.encoding;
    std::vector<double> x = t.hidden[static_cast<std::size_t>(l - 1)];
    if (l == c.skip) x.insert(x.end(), t.encoding.begin(), t.encoding.end());
    return x;
}

} // namespace

std::vector<double> nerf_encode_reference(const NerfConfig& c, double u, double v) {
    const double pi = 3.14159265358979323846;
    double p[2] = {2 * u - 1, 2 * v - 1};
    std::vector<double> e = {p[0], p[1]};
    for (int k = 0; k < c.frequencies; ++k) {
        double f = std::ldexp(pi, k);
        for (double q : p) {
            e.push_back(std::sin(f * q));
            e.push_back(std::cos(f * q));
        }
    }
    return e;
}

NerfTrace nerf_forward_reference(const NerfConfig& c, const std::vector<float>& model, double u,
                                 double v) {
    check_model(c, model);
    NerfTrace t;
    t.encoding = nerf_encode_reference(c, u, v);
    for (int l = 0; l < c.layer_count(); ++l) {
        std::vector<double> x = layer_input(c, t, l);
        const int in = c.layer_in(l), out = c.layer_out(l);
        const float* W = model.data() + c.layer_offset(l);
        std::vector<double> y(static_cast<std::size_t>(out));
        for (int j = 0; j < out; ++j) {
            double s = W[in * out + j];
            for (int k = 0; k < in; ++k)
                s += x[static_cast<std::size_t>(k)] * W[k * out + j];
            y[static_cast<std::size_t>(j)] = l < c.hidden_layers ? std::max(s, 0.0) : s;
        }
        if (l < c.hidden_layers)
            t.hidden.push_back(std::move(y));
        else
            t.out = y[0];
    }
    return t;
}

void nerf_backward_reference(const NerfConfig& c, const std::vector<float>& model,
                             const NerfTrace& t, double dout, std::vector<double>& grad) {
    check_model(c, model);
    if (grad.size() != c.total_params())
        throw Error(ErrorKind::InvalidArgument, "NeRF-MLP reference: one gradient per parameter");
    std::vector<double> d = {dout}; // d(loss)/d(layer output), before the ReLU's mask
    for (int l = c.hidden_layers; l >= 0; --l) {
        std::vector<double> x = layer_input(c, t, l);
        const int in = c.layer_in(l), out = c.layer_out(l);
        const float* W = model.data() + c.layer_offset(l);
        double* G = grad.data() + c.layer_offset(l);
        for (int j = 0; j < out; ++j) {
            G[in * out + j] += d[static_cast<std::size_t>(j)];
            for (int k = 0; k < in; ++k)
                G[k * out + j] += x[static_cast<std::size_t>(k)] * d[static_cast<std::size_t>(j)];
        }
        if (l == 0) break;
        // Into the predecessor's output (the encoding's part of a skip input has no parameters).
        const std::vector<double>& a = t.hidden[static_cast<std::size_t>(l - 1)];
        std::vector<double> dprev(static_cast<std::size_t>(c.hidden), 0.0);
        for (int k = 0; k < c.hidden; ++k) {
            if (a[static_cast<std::size_t>(k)] <= 0) continue;
            double s = 0;
            for (int j = 0; j < out; ++j)
                s += W[k * out + j] * d[static_cast<std::size_t>(j)];
            dprev[static_cast<std::size_t>(k)] = s;
        }
        d = std::move(dprev);
    }
}

std::vector<float> nerf_init(const NerfConfig& c, std::uint64_t seed) {
    c.validate();
    SplitMix64 rng(seed);
    std::vector<float> p(c.total_params(), 0.0f);
    for (int l = 0; l < c.layer_count(); ++l) {
        const int in = c.layer_in(l), out = c.layer_out(l);
        const bool last = l == c.hidden_layers;
        const double bound = std::sqrt((last ? 3.0 : 6.0) / in);
        float* W = p.data() + c.layer_offset(l);
        for (int i = 0; i < in * out; ++i)
            W[i] = static_cast<float>((2 * rng.uniform() - 1) * bound);
        if (last) W[in * out] = 0.5f;
    }
    return p;
}

TrainStepReference nerf_train_step_reference(const NerfConfig& c, const std::vector<float>& model,
                                             const std::vector<float>& samples, std::uint32_t nc,
                                             std::uint32_t nn, std::uint32_t nb,
                                             std::uint32_t seed32, std::uint32_t step,
                                             std::uint32_t batch, double huber_beta,
                                             std::uint32_t take_centres, std::uint32_t take_near) {
    check_model(c, model);
    if (samples.size() != 4u * (std::size_t(nc) + nn + nb) || batch == 0)
        throw Error(ErrorKind::InvalidArgument, "nerf_train_step_reference: sizes do not match");
    TrainStepReference out;
    out.grad.assign(c.total_params(), 0.0);
    if (nc + nn + nb == 0) return out;
    for (std::uint32_t s = 0; s < batch; ++s) {
        std::uint32_t i = train_sample_index(seed32, step, s, take_centres, take_near, nc, nn, nb);
        const float* p = &samples[4 * std::size_t(i)];
        NerfTrace t = nerf_forward_reference(c, model, p[0], p[1]);
        double g;
        out.loss += ref_smooth_l1(t.out - p[2], huber_beta, &g) / batch;
        nerf_backward_reference(c, model, t, g / batch, out.grad);
    }
    return out;
}

std::vector<float> nerf_render_reference(const NerfConfig& c, const std::vector<float>& model,
                                         const std::vector<std::uint8_t>& mask, int tex_size,
                                         int out_w, int out_h, const RenderSettings& s) {
    check_render_sizes(mask.size(), tex_size, out_w, out_h);
    const double k =
        fill_pixels_per_texel(render_pixels_per_texel(s, tex_size, out_w, out_h), s.spread);
    std::vector<float> img(std::size_t(out_w) * out_h);
    for (int y = 0; y < out_h; ++y)
        for (int x = 0; x < out_w; ++x) {
            // The texel holding the pixel's centre, in integers as the kernel finds it.
            const int col = (2 * x + 1) * tex_size / (2 * out_w),
                      row = (2 * y + 1) * tex_size / (2 * out_h);
            const std::uint8_t m = mask[std::size_t(row) * tex_size + col];
            double sdf = m == NOC_MASK_BAND ? nerf_forward_reference(c, model, (x + 0.5) / out_w,
                                                                     1.0 - (y + 0.5) / out_h)
                                                  .out
                         : m == NOC_MASK_INTERIOR ? 1.0
                                                  : 0.0;
            double o = std::clamp((sdf - s.threshold) * 2.0 * s.spread * k + 0.5, 0.0, 1.0);
            img[std::size_t(y) * out_w + x] =
                static_cast<float>(s.foreground * o + s.background * (1 - o));
        }
    return img;
}

double nerf_scene_opacity_reference(const NerfModels& m, std::uint32_t texture, double u, double v,
                                    double kpx, float threshold, float spread) {
    const std::uint32_t P = m.config.total_params();
    const std::size_t S = static_cast<std::size_t>(m.size);
    if (texture >= m.glyphs || m.params.size() != std::size_t(m.glyphs) * P ||
        m.masks.size() != std::size_t(m.glyphs) * S * S)
        throw Error(ErrorKind::InvalidArgument, "nerf_scene_opacity_reference: no such model");
    const std::size_t col = std::min(static_cast<std::size_t>(u * double(S)), S - 1),
                      row = std::min(static_cast<std::size_t>(v * double(S)), S - 1);
    const std::uint8_t state = m.masks[(texture * S + row) * S + col];
    double sdf = state == NOC_MASK_INTERIOR ? 1.0 : 0.0;
    if (state == NOC_MASK_BAND) {
        std::vector<float> model(m.params.begin() + std::ptrdiff_t(texture) * P,
                                 m.params.begin() + std::ptrdiff_t(texture + 1) * P);
        sdf = nerf_forward_reference(m.config, model, u, 1.0 - v).out;
    }
    return std::clamp((sdf - threshold) * 2.0 * spread * fill_pixels_per_texel(kpx, spread) + 0.5,
                      0.0, 1.0);
}

} // namespace noc

#include "noc/model/model_reference.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

std::size_t packed_grid_offset(const ModelConfig& c, int level) {
    std::size_t o = 0;
    for (int l = 0; l < level; ++l)
        o += c.grid_params(l);
    return o;
}

std::size_t packed_layer_offset(const ModelConfig& c, int layer) {
    std::size_t o = packed_grid_offset(c, c.levels);
    for (int l = 0; l < layer; ++l)
        o += c.layer_params(l);
    return o;
}

std::uint32_t grid_vertex_index(const ModelConfig& c, int level, std::uint32_t x, std::uint32_t y) {
    if (c.dense(level)) return y * static_cast<std::uint32_t>(c.resolution(level) + 1) + x;
    return ((x * 1u) ^ (y * 2654435761u)) & ((1u << c.log2_table_size) - 1);
}

namespace {

struct Cell {
    std::uint32_t idx[4];
    double w[4];
};

Cell cell(const ModelConfig& c, int level, Vec2 pos) {
    int R = c.resolution(level);
    // Same single-precision position arithmetic as the kernel, so cells agree at boundaries.
    float px = std::clamp(static_cast<float>(pos.x), 0.0f, 1.0f) * static_cast<float>(R);
    float py = std::clamp(static_cast<float>(pos.y), 0.0f, 1.0f) * static_cast<float>(R);
    int ix = std::min(static_cast<int>(std::floor(px)), R - 1);
    int iy = std::min(static_cast<int>(std::floor(py)), R - 1);
    double fx = double(px) - ix, fy = double(py) - iy;
    Cell out;
    const int xs[4] = {ix, ix + 1, ix, ix + 1}, ys[4] = {iy, iy, iy + 1, iy + 1};
    out.w[0] = (1 - fx) * (1 - fy);
    out.w[1] = fx * (1 - fy);
    out.w[2] = (1 - fx) * fy;
    out.w[3] = fx * fy;
    for (int k = 0; k < 4; ++k)
        out.idx[k] = grid_vertex_index(c, level, static_cast<std::uint32_t>(xs[k]),
                                       static_cast<std::uint32_t>(ys[k]));
    return out;
}

} // namespace

std::vector<double> ref_encode(const ModelConfig& c, const std::vector<float>& params, Vec2 pos) {
    std::vector<double> enc(static_cast<std::size_t>(c.inputs()));
    for (int l = 0; l < c.levels; ++l) {
        Cell ce = cell(c, l, pos);
        std::size_t base = packed_grid_offset(c, l);
        for (int f = 0; f < c.features; ++f) {
            double v = 0;
            for (int k = 0; k < 4; ++k)
                v += ce.w[k] * params[base + std::size_t(ce.idx[k]) * c.features + f];
            enc[static_cast<std::size_t>(l * c.features + f)] = v;
        }
    }
    return enc;
}

void ref_encode_backward(const ModelConfig& c, Vec2 pos, const std::vector<double>& denc,
                         std::vector<double>& grad) {
    for (int l = 0; l < c.levels; ++l) {
        Cell ce = cell(c, l, pos);
        std::size_t base = packed_grid_offset(c, l);
        for (int k = 0; k < 4; ++k)
            for (int f = 0; f < c.features; ++f)
                grad[base + std::size_t(ce.idx[k]) * c.features + f] +=
                    ce.w[k] * denc[static_cast<std::size_t>(l * c.features + f)];
    }
}

double ref_mlp_forward(const ModelConfig& c, const std::vector<float>& params,
                       const std::vector<double>& x, MlpTrace* trace) {
    std::vector<double> a = x;
    if (trace) trace->act.clear();
    for (int l = 0; l < c.layer_count(); ++l) {
        int in = c.layer_in(l), out = c.layer_out(l);
        std::size_t W = packed_layer_offset(c, l), B = W + std::size_t(in) * out;
        std::vector<double> y(static_cast<std::size_t>(out));
        for (int j = 0; j < out; ++j) {
            double s = params[B + j];
            for (int k = 0; k < in; ++k)
                s += a[k] * params[W + std::size_t(k) * out + j];
            y[j] = l < c.hidden_layers ? std::max(s, 0.0) : s;
        }
        a = y;
        if (trace && l < c.hidden_layers) trace->act.push_back(a);
    }
    if (trace) trace->out = a[0];
    return a[0];
}

std::vector<double> ref_mlp_backward(const ModelConfig& c, const std::vector<float>& params,
                                     const std::vector<double>& x, const MlpTrace& trace,
                                     double dout, std::vector<double>& grad) {
    std::vector<double> d{dout}; // d(loss)/d(pre-activation) of the current layer's outputs
    for (int l = c.layer_count() - 1; l >= 0; --l) {
        int in = c.layer_in(l), out = c.layer_out(l);
        const std::vector<double>& a = l == 0 ? x : trace.act[static_cast<std::size_t>(l - 1)];
        std::size_t W = packed_layer_offset(c, l), B = W + std::size_t(in) * out;
        std::vector<double> da(static_cast<std::size_t>(in), 0.0);
        for (int j = 0; j < out; ++j) {
            grad[B + j] += d[j];
            for (int k = 0; k < in; ++k) {
                grad[W + std::size_t(k) * out + j] += a[k] * d[j];
                da[k] += params[W + std::size_t(k) * out + j] * d[j];
            }
        }
        if (l == 0) return da;
        for (int k = 0; k < in; ++k)
            da[k] = a[k] > 0 ? da[k] : 0.0; // ReLU
        d = da;
    }
    return {};
}

double ref_predict(const ModelConfig& c, const std::vector<float>& params, Vec2 pos) {
    return ref_mlp_forward(c, params, ref_encode(c, params, pos));
}

double ref_smooth_l1(double e, double beta, double* grad) {
    double ae = std::fabs(e);
    if (ae < beta) {
        *grad = e / beta;
        return 0.5 * e * e / beta;
    }
    *grad = e > 0 ? 1.0 : -1.0;
    return ae - 0.5 * beta;
}

void ref_adam_step(std::vector<float>& params, std::vector<float>& m, std::vector<float>& v,
                   const std::vector<double>& grad, double lr, int t, const AdamSettings& s) {
    double bc1 = 1 - std::pow(s.beta1, t), bc2 = 1 - std::pow(s.beta2, t);
    for (std::size_t i = 0; i < params.size(); ++i) {
        double g = grad[i];
        double mm = s.beta1 * m[i] + (1 - s.beta1) * g;
        double vv = s.beta2 * v[i] + (1 - s.beta2) * g * g;
        m[i] = static_cast<float>(mm);
        v[i] = static_cast<float>(vv);
        params[i] = static_cast<float>(params[i] - lr * (mm / bc1) / (std::sqrt(vv / bc2) + s.eps));
    }
}

} // namespace noc

#include "noc/model/train_reference.hpp"

#include "noc/model/model_reference.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/kernel_contract.h"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>

namespace noc {

std::uint32_t train_hash(std::uint32_t x) {
    x ^= x >> 16;
    x *= NOC_HASH_MUL1;
    x ^= x >> 15;
    x *= NOC_HASH_MUL2;
    x ^= x >> 16;
    return x;
}

std::uint32_t train_sample_index(std::uint32_t seed32, std::uint32_t step, std::uint32_t s,
                                 std::uint32_t take_centres, std::uint32_t take_near,
                                 std::uint32_t nc, std::uint32_t nn, std::uint32_t nb,
                                 std::uint32_t take_pixels, std::uint32_t np) {
    std::uint32_t seed = seed32 ^ train_hash(step * NOC_STEP_MUL + NOC_STEP_ADD);
    std::uint32_t r = train_hash(seed ^ train_hash(s));
    if (s < take_centres && nc > 0) return r % nc;
    if (s < take_centres + take_near && nn > 0) return nc + r % nn;
    if (s < take_centres + take_near + take_pixels && np > 0) return nc + nn + nb + r % np;
    return nb > 0 ? nc + nn + r % nb : r % std::max(nc + nn, 1u);
}

TrainStepReference reference_train_step(const ModelConfig& c, const std::vector<float>& model,
                                        const std::vector<float>& samples, std::uint32_t nc,
                                        std::uint32_t nn, std::uint32_t nb, std::uint32_t seed32,
                                        std::uint32_t step, std::uint32_t batch, double huber_beta,
                                        std::uint32_t take_centres, std::uint32_t take_near,
                                        const PixelBatch& px) {
    if (samples.size() != 4u * (std::size_t(nc) + nn + nb) || model.size() != c.total_params() ||
        px.pixels.size() % 4 != 0)
        throw Error(ErrorKind::InvalidArgument, "reference_train_step: sizes do not match");
    const std::uint32_t np = px.take > 0 ? static_cast<std::uint32_t>(px.pixels.size() / 4) : 0;
    TrainStepReference out;
    out.grad.assign(c.total_params(), 0.0);
    if (nc + nn + nb == 0) return out; // the kernel skips glyphs without samples
    for (std::uint32_t s = 0; s < batch; ++s) {
        std::uint32_t i =
            train_sample_index(seed32, step, s, take_centres, take_near, nc, nn, nb, px.take, np);
        const float* p = i < nc + nn + nb ? &samples[4 * i] : &px.pixels[4 * (i - nc - nn - nb)];
        Vec2 pos{p[0], p[1]};
        std::vector<double> x = ref_encode(c, model, pos);
        MlpTrace trace;
        double pred = ref_mlp_forward(c, model, x, &trace);
        double g;
        if (p[3] > 0) {
            // A pixel of the image phase: its opacity against the target coverage.
            double o = p[3] * (pred - 0.5) + 0.5;
            out.loss +=
                px.weight * ref_smooth_l1(std::clamp(o, 0.0, 1.0) - p[2], huber_beta, &g) / batch;
            g = o > 0 && o < 1 ? px.weight * g * p[3] : 0.0;
        } else {
            const double w = p[3] < 0 ? -double(p[3]) : 1.0; // a weighted texel centre
            out.loss += w * ref_smooth_l1(pred - p[2], huber_beta, &g) / batch;
            g *= w;
        }
        std::vector<double> dx = ref_mlp_backward(c, model, x, trace, g / batch, out.grad);
        ref_encode_backward(c, pos, dx, out.grad);
    }
    return out;
}

namespace {

Vec2 unit_texel_centre(std::size_t i, int size) {
    Vec2 p = texel_centre(static_cast<int>(i % size), static_cast<int>(i / size), size);
    return {p.x / size, p.y / size};
}

void check_texel_sizes(const ModelConfig& c, const std::vector<float>& model, int size) {
    if (model.size() != c.total_params() || size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument, "texel feedback reference: sizes do not match");
}

} // namespace

std::vector<double> reference_texel_forward(const ModelConfig& c, const std::vector<float>& model,
                                            int size) {
    check_texel_sizes(c, model, size);
    std::vector<double> out(std::size_t(size) * size);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = std::clamp(ref_predict(c, model, unit_texel_centre(i, size)), 0.0, 1.0);
    return out;
}

std::vector<double> reference_texel_backward(const ModelConfig& c, const std::vector<float>& model,
                                             int size, const std::vector<float>& dtex) {
    check_texel_sizes(c, model, size);
    if (dtex.size() != std::size_t(size) * size)
        throw Error(ErrorKind::InvalidArgument, "reference_texel_backward: one gradient per texel");
    std::vector<double> grad(c.total_params(), 0.0);
    for (std::size_t i = 0; i < dtex.size(); ++i) {
        if (dtex[i] == 0.0f) continue;
        Vec2 pos = unit_texel_centre(i, size);
        std::vector<double> x = ref_encode(c, model, pos);
        MlpTrace trace;
        double out = ref_mlp_forward(c, model, x, &trace);
        double g = dtex[i];
        if ((out <= 0 && g > 0) || (out >= 1 && g < 0)) continue; // the clamp, as texel_backward
        ref_encode_backward(c, pos, ref_mlp_backward(c, model, x, trace, g, grad), grad);
    }
    return grad;
}

} // namespace noc

#include "noc/baseline/gaussian_trainer.hpp"

#include "noc/baseline/gaussian_device.hpp"
#include "noc/baseline/gaussian_reference.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/model/model_init.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace noc {

GaussianTrainer::GaussianTrainer(Runtime& runtime, const GaussianConfig& config,
                                 const GaussianSettings& settings)
    : runtime_(&runtime), config_(config), settings_(settings) {
    config_.validate();
    settings_.validate();
}

GaussianModels
GaussianTrainer::train(const std::vector<const PreparedShape*>& shapes,
                       const std::vector<std::uint32_t>& keys, int size,
                       const std::function<void(const GaussianProgress&)>& progress) {
    if (shapes.size() != keys.size())
        throw Error(ErrorKind::InvalidArgument, "gaussian training: one key per glyph");
    if (size < 1 || size > kMaxGaussianImageSide)
        throw Error(ErrorKind::InvalidArgument, "gaussian training: texel square out of range");
    const int n = settings_.train_size;
    const std::size_t pix = std::size_t(n) * n, pp = config_.total_params();
    if (shapes.size() > 1000000 || shapes.size() * pix > (std::size_t(1) << 24))
        throw Error(ErrorKind::InvalidArgument,
                    "gaussian training: " + std::to_string(shapes.size()) + " glyphs at " +
                        std::to_string(n) + "² pixels exceed one run (2^24 pixels); train fewer");
    const std::uint32_t G = static_cast<std::uint32_t>(shapes.size());
    GaussianModels m;
    m.config = config_;
    m.glyphs = G;
    m.size = size;
    m.last_loss.assign(G, 0.0);
    if (G == 0) return m;
    Runtime& rt = *runtime_;
    // One working set for the whole batch: every step is one launch per pass for all glyphs.
    GaussianSplatter sp(rt, config_, G, size, n, n);

    std::vector<float> targets(G * pix);
    m.params.resize(G * pp);
    for (std::uint32_t g = 0; g < G; ++g) {
        if (!shapes[g]) throw Error(ErrorKind::InvalidArgument, "gaussian training: null shape");
        std::vector<float> c = coverage_reference(*shapes[g], size, n, n, settings_.subrows);
        std::vector<float> p =
            init_gaussians(config_, settings_, c, n, size, glyph_seed(settings_.seed, keys[g]));
        std::copy(c.begin(), c.end(), targets.begin() + g * pix);
        std::copy(p.begin(), p.end(), m.params.begin() + g * pp);
    }

    const std::string what = "the Gaussian training state of " + std::to_string(G) + " glyphs";
    const std::size_t bytes = m.params.size() * sizeof(float);
    cl::Buffer bp = upload(rt, m.params, what, Access::ReadWrite);
    cl::Buffer bm = device_buffer(rt, bytes, what), bv = device_buffer(rt, bytes, what);
    cl::Buffer bg = device_buffer(rt, bytes, what);
    fill_zero(rt, bm, bytes, what);
    fill_zero(rt, bv, bytes, what);
    cl::Buffer bt = upload(rt, targets, "the Gaussian training targets");
    cl::Buffer bl = device_buffer(rt, G * sizeof(float), what);
    Kernel adam(rt, sp.program(), "adam_flat_step");
    const std::size_t local = launch_params(rt.info()).adam_local;
    const cl::NDRange adam_global(round_up(m.params.size(), local));
    const AdamSettings& a = settings_.adam;
    const float beta = static_cast<float>(settings_.huber_beta);

    const int iters = settings_.iterations;
    std::vector<float> losses(G);
    finish(rt, "uploading " + what); // time the training loop only
    auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    for (int t = 0; t < iters; ++t) {
        sp.bin(bp);
        sp.loss_and_gradients(bp, bt, beta, bg);
        const bool report = t + 1 == iters || (t + 1) % settings_.report_every == 0;
        if (report) sp.loss_sums(bl); // the loss of the parameters before this step
        adam.launch(adam_global, cl::NDRange(local), bp, bm, bv, bg, cl_uint(pp), cl_uint(G),
                    cl_uint(1), static_cast<float>(gaussian_learning_rate(settings_, t)),
                    static_cast<float>(a.beta1), static_cast<float>(a.beta2),
                    static_cast<float>(a.eps), static_cast<float>(1 - std::pow(a.beta1, t + 1)),
                    static_cast<float>(1 - std::pow(a.beta2, t + 1)));
        sp.project(bp);
        if (!report) continue;
        download_bytes(rt, bl, 0, G * sizeof(float), losses.data(), "the Gaussian losses");
        double mean = 0;
        for (std::uint32_t g = 0; g < G; ++g) {
            m.last_loss[g] = losses[g];
            mean += losses[g] / double(G);
            if (!std::isfinite(losses[g])) {
                char key[16];
                std::snprintf(key, sizeof key, "U+%04X", static_cast<unsigned>(keys[g]));
                throw Error(ErrorKind::InvalidArgument,
                            "gaussian training diverged at iteration " + std::to_string(t + 1) +
                                ": the loss of glyph " + key + " is not finite (lower lr)");
            }
        }
        if (progress) {
            GaussianProgress p;
            p.iteration = t + 1;
            p.iterations = iters;
            p.loss = mean;
            p.elapsed_s = elapsed();
            p.eta_s = p.elapsed_s / (t + 1) * (iters - t - 1);
            progress(p);
        }
    }
    download_bytes(rt, bp, 0, bytes, m.params.data(), "the trained Gaussians");
    m.seconds = elapsed();
    return m;
}

} // namespace noc

#include "noc/baseline/gaussian_trainer.hpp"

#include "noc/baseline/gaussian_device.hpp"
#include "noc/baseline/gaussian_reference.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/model/adam_state.hpp"
#include "noc/model/model_init.hpp"
#include "noc/model/training_loop.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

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
    cl::Buffer bp = upload(rt, m.params, what, Access::ReadWrite);
    // One gradient block per glyph: the splatter's backward pass writes it whole.
    FlatAdam adam(rt, sp.program(), bp, pp, G, 1, settings_.adam, what);
    cl::Buffer bt = upload(rt, targets, "the Gaussian training targets");
    cl::Buffer bl = device_buffer(rt, G * sizeof(float), what);
    const float beta = static_cast<float>(settings_.huber_beta);

    const int iters = settings_.iterations;
    std::vector<float> losses(G);
    TrainingClock clock;
    run_training_loop(
        rt, what, iters, settings_.report_every, clock,
        [&](int t, bool reporting) {
            sp.bin(bp);
            sp.loss_and_gradients(bp, bt, beta, adam.gradients());
            if (reporting) sp.loss_sums(bl); // the loss of the parameters before this step
            adam.apply(gaussian_learning_rate(settings_, t));
            sp.project(bp);
        },
        [&](int done, double seconds) {
            download_bytes(rt, bl, 0, G * sizeof(float), losses.data(), "the Gaussian losses");
            double mean = 0;
            for (std::uint32_t g = 0; g < G; ++g) {
                m.last_loss[g] = losses[g];
                mean += losses[g] / double(G);
                if (!std::isfinite(losses[g])) {
                    char key[16];
                    std::snprintf(key, sizeof key, "U+%04X", static_cast<unsigned>(keys[g]));
                    throw Error(ErrorKind::InvalidArgument,
                                "gaussian training diverged at iteration " + std::to_string(done) +
                                    ": the loss of glyph " + key + " is not finite (lower lr)");
                }
            }
            if (progress) {
                GaussianProgress p;
                p.iteration = done;
                p.iterations = iters;
                p.loss = mean;
                p.elapsed_s = seconds;
                p.eta_s = p.elapsed_s / done * (iters - done);
                progress(p);
            }
        });
    download_bytes(rt, bp, 0, m.params.size() * sizeof(float), m.params.data(),
                   "the trained Gaussians");
    m.seconds = clock.elapsed();
    return m;
}

} // namespace noc

#include "noc/baseline/nerf_trainer.hpp"

#include "noc/baseline/nerf_reference.hpp"
#include "noc/baseline/nerf_train_launch.hpp"
#include "noc/model/adam_state.hpp"
#include "noc/model/model_init.hpp"
#include "noc/model/train_report.hpp"
#include "noc/model/training_loop.hpp"
#include "noc/model/training_samples.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"

#include <cmath>

namespace noc {

NerfTrainer::NerfTrainer(Runtime& runtime, const NerfConfig& config, const TrainSettings& settings)
    : runtime_(&runtime), config_(config), settings_(settings) {
    config_.validate();
    settings_.validate();
    if (settings_.image.iterations > 0)
        throw Error(ErrorKind::InvalidArgument,
                    "the NeRF-MLP baseline trains on the SDF samples only (no image phase)");
}

NerfModels NerfTrainer::train(const std::vector<const PreparedShape*>& shapes,
                              const std::vector<std::uint32_t>& keys, int size, double spread,
                              const std::function<void(const TrainProgress&)>& progress) {
    if (shapes.size() != keys.size())
        throw Error(ErrorKind::InvalidArgument, "NeRF-MLP training: one key per glyph");
    if (shapes.size() > 100000)
        throw Error(ErrorKind::InvalidArgument, "NeRF-MLP training: too many glyphs in one run");
    const std::uint32_t G = static_cast<std::uint32_t>(shapes.size());
    const std::uint32_t P = config_.total_params();
    NerfModels result;
    result.config = config_;
    result.glyphs = G;
    result.size = size;
    if (G == 0) return result;
    Runtime& rt = *runtime_;
    // The launch first: a device it cannot fit is refused before any work.
    cl::Program prog = nerf_training_program(rt, config_);
    TrainLaunchChoice choice;
    choice.shape = shape_;
    NerfStepLauncher step(rt, prog, config_, settings_.batch, choice);
    last_shape_ = step.plan().shape;

    // The NOC trainer's samples: exact grids for the masks, then the three sections.
    SdfSampler sampler(rt);
    DeviceShapes dev_shapes = sampler.upload(shapes);
    std::vector<SdfGrid> exact = sampler.sample_grids(dev_shapes, size, spread);
    for (const SdfGrid& e : exact)
        result.masks.insert(result.masks.end(), e.mask.begin(), e.mask.end());
    std::vector<std::uint64_t> seeds(G);
    std::vector<std::uint32_t> seed32(G);
    for (std::uint32_t g = 0; g < G; ++g) {
        seeds[g] = glyph_seed(settings_.seed, keys[g]);
        seed32[g] = static_cast<std::uint32_t>(seeds[g] >> 32);
    }
    TrainingSamples samples = build_training_samples(sampler, dev_shapes, shapes, exact, spread,
                                                     seeds, settings_.samples);
    std::vector<float> params(std::size_t(G) * P);
    for (std::uint32_t g = 0; g < G; ++g) {
        std::vector<float> m = nerf_init(config_, seeds[g]);
        std::copy(m.begin(), m.end(), params.begin() + std::ptrdiff_t(g) * P);
    }

    const std::string what = "the training state of " + std::to_string(G) + " NeRF-MLP models";
    cl::Buffer bp = upload(rt, params, what, Access::ReadWrite);
    cl::Buffer bsamples = upload(rt, samples.samples, "training samples");
    cl::Buffer bglyphs = upload(rt, glyph_step_info(samples.info, {}, seed32), "training samples");
    std::vector<float> losses(std::size_t(G) * NOC_CHUNKS);
    cl::Buffer bloss = device_buffer(rt, losses.size() * sizeof(float), what, Access::WriteOnly);

    // Gradients in NOC_CHUNKS blocks per model, one per (glyph, chunk).
    FlatAdam adam(rt, prog, bp, P, G, NOC_CHUNKS, settings_.adam, what);
    const NerfStepBuffers buffers{bp, adam.gradients(), bsamples, bglyphs, bloss};
    const int batch = settings_.batch, iters = settings_.iterations;
    NocTrainStep st{};
    st.take_centres = static_cast<cl_uint>(std::lround(batch * settings_.frac_centres));
    st.take_near = static_cast<cl_uint>(std::lround(batch * settings_.frac_near));
    st.huber_beta = static_cast<float>(settings_.huber_beta);
    result.last_loss.assign(G, 0.0);

    TrainingClock clock;
    run_training_loop(
        rt, what, iters, settings_.report_every, clock,
        [&](int t, bool) {
            st.step = static_cast<cl_uint>(t);
            step.run(buffers, G, st);
            adam.apply(learning_rate(settings_, t));
        },
        [&](int done, double seconds) {
            download_bytes(rt, bloss, 0, losses.size() * sizeof(float), losses.data(),
                           "the training losses");
            const double mean = gather_chunk_losses(losses, keys, done, result.last_loss);
            if (progress) progress(train_progress(done, iters, mean, seconds, batch, G));
        });
    download_bytes(rt, bp, 0, params.size() * sizeof(float), params.data(),
                   "the trained NeRF-MLP parameters");
    result.seconds = clock.elapsed();
    result.params = std::move(params);
    return result;
}

} // namespace noc

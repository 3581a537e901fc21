#include "noc/baseline/nerf_trainer.hpp"

#include "noc/baseline/nerf_reference.hpp"
#include "noc/model/adam_state.hpp"
#include "noc/model/model_init.hpp"
#include "noc/model/train_report.hpp"
#include "noc/model/training_loop.hpp"
#include "noc/model/training_samples.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/loop_limit.hpp"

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
    // A nerf_train_step work-item runs a whole gradient chunk of the batch.
    require_unlimited_loops(rt, "nerf_train_step");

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
    cl::Buffer binfo = upload(rt, samples.info, "training samples");
    cl::Buffer bseed = upload(rt, seed32, what);
    std::vector<float> losses(std::size_t(G) * NOC_CHUNKS);
    cl::Buffer bloss = device_buffer(rt, losses.size() * sizeof(float), what, Access::WriteOnly);

    cl::Program prog =
        build_program(rt,
                      {"model/smooth_l1.cl", "model/adam.cl", "model/batch_samples.cl",
                       "model/vector_sum.cl", "baseline/nerf.cl", "baseline/nerf_train.cl"},
                      config_.to_defines());
    // Gradients in NOC_CHUNKS blocks per model, one per nerf_train_step work-item.
    FlatAdam adam(rt, prog, bp, P, G, NOC_CHUNKS, settings_.adam, what);
    Kernel step_k(rt, prog, "nerf_train_step");
    const int batch = settings_.batch, iters = settings_.iterations;
    const cl_uint take_centres = static_cast<cl_uint>(std::lround(batch * settings_.frac_centres));
    const cl_uint take_near = static_cast<cl_uint>(std::lround(batch * settings_.frac_near));
    result.last_loss.assign(G, 0.0);

    TrainingClock clock;
    run_training_loop(
        rt, what, iters, settings_.report_every, clock,
        [&](int t, bool) {
            step_k.launch(cl::NDRange(NOC_CHUNKS, G), cl::NDRange(1, 1), bp, adam.gradients(),
                          bsamples, binfo, bseed, static_cast<cl_uint>(t),
                          static_cast<cl_uint>(batch), static_cast<float>(settings_.huber_beta),
                          take_centres, take_near, bloss);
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

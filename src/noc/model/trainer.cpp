#include "noc/model/trainer.hpp"

#include "noc/model/model_init.hpp"
#include "noc/model/model_optimizer.hpp"
#include "noc/model/model_program.hpp"
#include "noc/model/pixel_samples.hpp"
#include "noc/model/train_launch.hpp"
#include "noc/model/train_report.hpp"
#include "noc/model/training_loop.hpp"
#include "noc/model/training_samples.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"

#include <cmath>

namespace noc {

Trainer::Trainer(Runtime& runtime, const ModelConfig& config, const TrainSettings& settings)
    : runtime_(&runtime), config_(config), settings_(settings) {
    config_.validate();
    settings_.validate();
}

TrainResult Trainer::train(const std::vector<const PreparedShape*>& shapes,
                           const std::vector<std::uint32_t>& keys, int size, double spread,
                           const std::function<void(const TrainProgress&)>& progress,
                           const std::vector<float>* initial) {
    if (shapes.size() != keys.size())
        throw Error(ErrorKind::InvalidArgument, "train: one key per glyph");
    if (shapes.size() > 1000000)
        throw Error(ErrorKind::InvalidArgument, "train: too many glyphs in one run");
    const std::uint32_t G = static_cast<std::uint32_t>(shapes.size());
    TrainResult result;
    result.layout = CacheBufferLayout(config_, G);
    if (G == 0) return result;
    Runtime& rt = *runtime_;
    SdfSampler sampler(rt);
    DeviceShapes dev_shapes = sampler.upload(shapes);
    result.exact = sampler.sample_grids(dev_shapes, size, spread);
    std::vector<std::uint64_t> seeds(G);
    for (std::uint32_t g = 0; g < G; ++g)
        seeds[g] = glyph_seed(settings_.seed, keys[g]);
    TrainingSamples samples = build_training_samples(sampler, dev_shapes, shapes, result.exact,
                                                     spread, seeds, settings_.samples);

    const CacheBufferLayout& layout = result.layout;
    std::vector<float> params(layout.total_floats(), 0.0f);
    if (initial) {
        if (initial->size() != params.size())
            throw Error(ErrorKind::InvalidArgument, "train: the initial parameters do not fit " +
                                                        std::to_string(G) +
                                                        " models of this configuration");
        params = *initial;
    } else {
        for (std::uint32_t g = 0; g < G; ++g)
            layout.scatter_model(g, init_model(config_, seeds[g]), params);
    }
    const ImagePhaseSettings& image = settings_.image;
    PixelSamples pixels;
    if (image.iterations > 0) pixels = build_pixel_samples(shapes, size, spread, seeds, image);
    if (pixels.pixels.empty()) pixels.pixels.assign(4, 0.0f); // a buffer the kernel never reads
    std::vector<std::uint32_t> seed32(G);
    for (std::uint32_t g = 0; g < G; ++g)
        seed32[g] = static_cast<std::uint32_t>(seeds[g] >> 32);

    const int batch = settings_.batch;
    cl_uint take_centres = static_cast<cl_uint>(std::lround(batch * settings_.frac_centres));
    cl_uint take_near = static_cast<cl_uint>(std::lround(batch * settings_.frac_near));
    // The image phase gives frac_pixels of the batch to pixels; the SDF sections keep their ratios.
    const double keep = 1.0 - image.frac_pixels;
    cl_uint image_centres =
        static_cast<cl_uint>(std::lround(batch * keep * settings_.frac_centres));
    cl_uint image_near = static_cast<cl_uint>(std::lround(batch * keep * settings_.frac_near));
    cl_uint take_pixels = static_cast<cl_uint>(std::lround(batch * image.frac_pixels));
    std::vector<float> losses(static_cast<std::size_t>(G) * NOC_CHUNKS);
    result.last_loss.assign(G, 0.0);

    const std::string what = "the training state of " + std::to_string(G) + " glyph models";
    cl::Program prog = training_program(rt, config_);
    ModelOptimizer opt(rt, prog, layout, params, settings_.adam, what);
    cl::Buffer bsamples = upload(rt, samples.samples, "training samples");
    cl::Buffer bpixels = upload(rt, pixels.pixels, "the image phase's pixels");
    cl::Buffer bglyphs =
        upload(rt, glyph_step_info(samples.info, pixels.info, seed32), "training samples");
    cl::Buffer bloss = device_buffer(rt, losses.size() * sizeof(float), what, Access::WriteOnly);
    // The device holds them now: a group's host memory is its grids and parameters.
    samples = TrainingSamples{};
    pixels = PixelSamples{};

    TrainLaunchChoice choice;
    choice.shape = shape_;
    TrainStepLauncher step(rt, prog, config_, batch, choice);
    result.shape = step.plan().shape;
    const TrainStepBuffers buffers{opt.params(),
                                   opt.transposed(),
                                   opt.directory(),
                                   opt.gradients(),
                                   opt.gradient_directory(),
                                   bsamples,
                                   bpixels,
                                   bglyphs,
                                   bloss};
    const int sdf_iters = settings_.iterations, iters = sdf_iters + image.iterations;
    TrainingClock clock;
    run_training_loop(
        rt, what, iters, settings_.report_every, clock,
        [&](int t, bool) {
            const bool img = t >= sdf_iters;
            NocTrainStep st{};
            st.step = static_cast<cl_uint>(t);
            st.take_centres = img ? image_centres : take_centres;
            st.take_near = img ? image_near : take_near;
            st.take_pixels = img ? take_pixels : 0u;
            st.huber_beta = static_cast<float>(settings_.huber_beta);
            st.image_weight = static_cast<float>(image.weight);
            step.run(buffers, G, st);
            opt.apply(img ? image_learning_rate(image, t - sdf_iters)
                          : learning_rate(settings_, t));
        },
        [&](int done, double seconds) {
            download_bytes(rt, bloss, 0, losses.size() * sizeof(float), losses.data(),
                           "the training losses");
            const double mean = gather_chunk_losses(losses, keys, done, result.last_loss);
            if (progress) progress(train_progress(done, iters, mean, seconds, batch, G));
        },
        settings_.report_seconds);
    result.params = opt.read_params("the trained parameters");
    result.seconds = clock.elapsed();
    return result;
}

} // namespace noc

#include "noc/model/trainer.hpp"

#include "noc/model/model_init.hpp"
#include "noc/model/model_program.hpp"
#include "noc/model/pixel_samples.hpp"
#include "noc/model/train_report.hpp"
#include "noc/model/training_samples.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/launch_params.hpp"
#include "noc/runtime/loop_limit.hpp"

#include <chrono>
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
    // A train_step work-item runs a whole gradient chunk of the batch.
    require_unlimited_loops(rt, "train_step");

    SdfSampler sampler(rt);
    DeviceShapes dev_shapes = sampler.upload(shapes);
    result.exact = sampler.sample_grids(dev_shapes, size, spread);
    std::vector<std::uint64_t> seeds(G);
    for (std::uint32_t g = 0; g < G; ++g)
        seeds[g] = glyph_seed(settings_.seed, keys[g]);
    TrainingSamples samples = build_training_samples(sampler, dev_shapes, shapes, result.exact,
                                                     spread, seeds, settings_.samples);

    const CacheBufferLayout& layout = result.layout;
    // One gradient block per (glyph, chunk), laid out like G * NOC_CHUNKS models.
    CacheBufferLayout glayout(config_, G * static_cast<std::uint32_t>(NOC_CHUNKS));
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
    if (pixels.info.empty()) pixels.info.assign(2 * std::size_t(G), 0u);
    std::vector<std::uint32_t> dir = layout.directory(), gdir = glayout.directory();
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
    const std::size_t bytes = params.size() * sizeof(float);
    cl::Buffer bp = upload(rt, params, what, Access::ReadWrite);
    cl::Buffer bpt = upload(rt, layout.transposed_weights(params), what, Access::ReadWrite);
    cl::Buffer bm = device_buffer(rt, bytes, what), bv = device_buffer(rt, bytes, what);
    cl::Buffer bg = device_buffer(rt, glayout.total_bytes(), what);
    fill_zero(rt, bm, bytes, what);
    fill_zero(rt, bv, bytes, what);
    fill_zero(rt, bg, glayout.total_bytes(), what);
    cl::Buffer bdir = upload(rt, dir, what), bgdir = upload(rt, gdir, what);
    cl::Buffer bsamples = upload(rt, samples.samples, "training samples");
    cl::Buffer binfo = upload(rt, samples.info, "training samples");
    cl::Buffer bpixels = upload(rt, pixels.pixels, "the image phase's pixels");
    cl::Buffer bpinfo = upload(rt, pixels.info, "the image phase's pixels");
    cl::Buffer bseed = upload(rt, seed32, what);
    cl::Buffer bloss = device_buffer(rt, losses.size() * sizeof(float), what, Access::WriteOnly);
    // The device holds them now: a group's host memory is its grids and parameters.
    samples = TrainingSamples{};
    pixels = PixelSamples{};

    cl::Program prog = training_program(rt, config_);
    Kernel step_k(rt, prog, "train_step"), adam_k(rt, prog, "adam_step");
    const std::size_t adam_local = launch_params(rt.info()).adam_local;
    const cl::NDRange adam_global(round_up(params.size(), adam_local));
    const AdamSettings& adam = settings_.adam;

    const int sdf_iters = settings_.iterations, iters = sdf_iters + image.iterations;
    finish(rt, "uploading " + what); // time the training loop only
    auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    for (int t = 0; t < iters; ++t) {
        // A work-item per (chunk, glyph): the chunks' gradient blocks keep the sum ordered.
        const bool img = t >= sdf_iters;
        step_k.launch(cl::NDRange(NOC_CHUNKS, G), cl::NDRange(1, 1), bp, bpt, bdir, bg, bgdir,
                      bsamples, binfo, bpixels, bpinfo, bseed, static_cast<cl_uint>(t),
                      static_cast<cl_uint>(batch), static_cast<float>(settings_.huber_beta),
                      img ? image_centres : take_centres, img ? image_near : take_near,
                      img ? take_pixels : 0u, static_cast<float>(image.weight), bloss);
        const double lr =
            img ? image_learning_rate(image, t - sdf_iters) : learning_rate(settings_, t);
        adam_k.launch(adam_global, cl::NDRange(adam_local), bp, bpt, bm, bv, bg, bdir, bgdir,
                      static_cast<cl_uint>(dir.size() / 3), static_cast<cl_uint>(G),
                      static_cast<float>(lr), static_cast<float>(adam.beta1),
                      static_cast<float>(adam.beta2), static_cast<float>(adam.eps),
                      static_cast<float>(1 - std::pow(adam.beta1, t + 1)),
                      static_cast<float>(1 - std::pow(adam.beta2, t + 1)));
        bool last = t + 1 == iters;
        if (last || (t + 1) % settings_.report_every == 0) {
            download_bytes(rt, bloss, 0, losses.size() * sizeof(float), losses.data(),
                           "the training losses");
            const double mean = gather_chunk_losses(losses, keys, t + 1, result.last_loss);
            if (progress) progress(train_progress(t + 1, iters, mean, elapsed(), batch, G));
        }
    }
    download_bytes(rt, bp, 0, bytes, params.data(), "the trained parameters");
    result.seconds = elapsed();
    result.params = std::move(params);
    return result;
}

} // namespace noc

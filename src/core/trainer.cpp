#include "noc/trainer.hpp"

#include "noc/errors.hpp"
#include "noc/model_init.hpp"
#include "noc/model_kernels.hpp"

#include <chrono>
#include <cmath>

namespace noc {

void TrainSettings::validate() const {
    auto bad = [](const std::string& w) {
        throw Error(ErrorKind::InvalidArgument, "training: " + w);
    };
    if (iterations < 0 || iterations > 10000000) bad("iterations out of range");
    int quantum = kTrainChunks * kModelTile;
    if (batch < quantum || batch > (1 << 24) || batch % quantum != 0)
        bad("batch must be a positive multiple of " + std::to_string(quantum) + " up to 2^24");
    if (!(lr > 0) || !(lr_decay > 0) || decay_every < 1) bad("learning-rate schedule invalid");
    if (!(huber_beta > 0)) bad("smooth L1 beta must be positive");
    if (!(frac_centres >= 0) || !(frac_near >= 0) || frac_centres + frac_near > 1)
        bad("batch fractions must be non-negative and sum to at most 1");
    if (report_every < 1) bad("report interval must be positive");
}

Trainer::Trainer(Runtime& runtime, const ModelConfig& config, const TrainSettings& settings)
    : runtime_(&runtime), config_(config), settings_(settings) {
    config_.validate();
    settings_.validate();
}

TrainResult Trainer::train(const std::vector<const PreparedShape*>& shapes,
                           const std::vector<std::uint32_t>& keys, int size, double spread,
                           const std::function<void(const TrainProgress&)>& progress) {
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
    SamplePool pool =
        build_sample_pool(sampler, dev_shapes, shapes, result.exact, spread, seeds, settings_.pool);

    const CacheBufferLayout& layout = result.layout;
    CacheBufferLayout glayout(config_, G * static_cast<std::uint32_t>(kTrainChunks));
    std::vector<float> params(layout.total_floats(), 0.0f);
    for (std::uint32_t g = 0; g < G; ++g)
        layout.scatter_model(g, init_model(config_, seeds[g]), params);
    std::vector<std::uint32_t> dir = layout.directory(), gdir = glayout.directory();
    std::vector<std::uint32_t> seed32(G);
    for (std::uint32_t g = 0; g < G; ++g)
        seed32[g] = static_cast<std::uint32_t>(seeds[g] >> 32);

    const int batch = settings_.batch;
    cl_uint take_centres = static_cast<cl_uint>(std::lround(batch * settings_.frac_centres));
    cl_uint take_near = static_cast<cl_uint>(std::lround(batch * settings_.frac_near));
    std::vector<float> losses(static_cast<std::size_t>(G) * kTrainChunks);
    result.last_loss.assign(G, 0.0);
    auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    try {
        cl::Context ctx = rt.context();
        cl::CommandQueue& q = rt.queue();
        cl::Program prog = model_program(rt, config_);
        cl::Kernel step_k(prog, "train_step"), adam_k(prog, "adam_step");
        auto ro = [&](auto& v) {
            return cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, v.size() * sizeof(v[0]),
                              v.data());
        };
        cl::Buffer bp(ctx, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, params.size() * 4,
                      params.data());
        std::vector<float> transposed = layout.transposed_weights(params);
        cl::Buffer bpt(ctx, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, params.size() * 4,
                       transposed.data());
        cl::Buffer bm(ctx, CL_MEM_READ_WRITE, params.size() * 4);
        cl::Buffer bv(ctx, CL_MEM_READ_WRITE, params.size() * 4);
        cl::Buffer bg(ctx, CL_MEM_READ_WRITE, glayout.total_bytes());
        q.enqueueFillBuffer(bm, 0.0f, 0, params.size() * 4);
        q.enqueueFillBuffer(bv, 0.0f, 0, params.size() * 4);
        q.enqueueFillBuffer(bg, 0.0f, 0, glayout.total_bytes());
        cl::Buffer bdir = ro(dir), bgdir = ro(gdir), bpool = ro(pool.samples),
                   binfo = ro(pool.info), bseed = ro(seed32);
        cl::Buffer bloss(ctx, CL_MEM_WRITE_ONLY, losses.size() * 4);

        // Argument 8 of train_step (the step) and 9, 13, 14 of adam_step change every step.
        set_kernel_args(step_k, 0, bp, bpt, bdir, bg, bgdir, bpool, binfo, bseed);
        set_kernel_args(step_k, 9, static_cast<cl_uint>(batch),
                        static_cast<float>(settings_.huber_beta), take_centres, take_near, bloss);
        set_kernel_args(adam_k, 0, bp, bpt, bm, bv, bg, bdir, bgdir,
                        static_cast<cl_uint>(dir.size() / 3), static_cast<cl_uint>(G));
        set_kernel_args(adam_k, 10, static_cast<float>(settings_.adam.beta1),
                        static_cast<float>(settings_.adam.beta2),
                        static_cast<float>(settings_.adam.eps));
        const std::size_t adam_local = 64;
        std::size_t adam_global = (params.size() + adam_local - 1) / adam_local * adam_local;

        const int iters = settings_.iterations;
        q.finish(); // uploads done: time the training loop only
        t0 = std::chrono::steady_clock::now();
        for (int t = 0; t < iters; ++t) {
            step_k.setArg(8, static_cast<cl_uint>(t));
            q.enqueueNDRangeKernel(step_k, cl::NullRange, cl::NDRange(kTrainChunks, G),
                                   cl::NDRange(1, 1));
            double lr = settings_.lr * std::pow(settings_.lr_decay, t / settings_.decay_every);
            adam_k.setArg(9, static_cast<float>(lr));
            adam_k.setArg(13, static_cast<float>(1 - std::pow(settings_.adam.beta1, t + 1)));
            adam_k.setArg(14, static_cast<float>(1 - std::pow(settings_.adam.beta2, t + 1)));
            q.enqueueNDRangeKernel(adam_k, cl::NullRange, cl::NDRange(adam_global),
                                   cl::NDRange(adam_local));
            bool last = t + 1 == iters;
            if (last || (t + 1) % settings_.report_every == 0) {
                q.enqueueReadBuffer(bloss, CL_TRUE, 0, losses.size() * 4, losses.data());
                double mean = 0;
                for (std::uint32_t g = 0; g < G; ++g) {
                    double l = 0;
                    for (int c = 0; c < kTrainChunks; ++c)
                        l += losses[g * kTrainChunks + c];
                    result.last_loss[g] = l;
                    mean += l / G;
                }
                if (progress) {
                    TrainProgress p;
                    p.iteration = t + 1;
                    p.iterations = iters;
                    p.loss = mean;
                    p.elapsed_s = elapsed();
                    double per_step = p.elapsed_s / (t + 1);
                    p.samples_per_s = double(batch) * G / per_step;
                    p.glyphs_per_s = G / (per_step * iters);
                    p.eta_s = per_step * (iters - t - 1);
                    progress(p);
                }
            }
        }
        q.enqueueReadBuffer(bp, CL_TRUE, 0, params.size() * 4, params.data());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "training " + std::to_string(G) + " glyph models");
    }
    result.seconds = elapsed();
    result.params = std::move(params);
    return result;
}

} // namespace noc

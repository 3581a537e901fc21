#include "noc/baseline/nerf_train_launch.hpp"

#include <cmath>

namespace noc {

std::vector<std::string> nerf_training_sources() {
    return {"model/smooth_l1.cl",    "model/adam.cl",       "model/batch_samples.cl",
            "model/train_chunk.cl",  "model/vector_sum.cl", "baseline/nerf.cl",
            "baseline/nerf_train.cl"};
}

cl::Program nerf_training_program(Runtime& runtime, const NerfConfig& config) {
    return build_program(runtime, nerf_training_sources(), config.to_defines());
}

std::size_t nerf_group_scratch_floats(const NerfConfig& c, std::uint32_t round) {
    // The encodings, every hidden layer's activations, dout and the losses.
    return round * (std::size_t(c.inputs()) + std::size_t(c.hidden_layers) * c.hidden + 2);
}

namespace {

double ceil_div(double n, double d) {
    return std::ceil(n / d);
}

// A loop of `trips` iterations whose body runs `body` iterations of inner loops.
double loop(double trips, double body = 0) {
    return trips + 1 + trips * body;
}

std::size_t nerf_scratch_bytes(const NerfConfig& c, std::uint32_t round) {
    return round * 4 * sizeof(float) + nerf_group_scratch_floats(c, round) * sizeof(float);
}

} // namespace

double nerf_loop_iterations_per_position(const NerfConfig& c, TrainShape shape, std::size_t local,
                                         std::uint32_t round) {
    const double T = NOC_TILE, F = c.frequencies, IN = c.inputs(), H = c.hidden,
                 NV = c.hidden / 16.0, LH = c.hidden_layers;
    // Rows of layer l's weights that its forward and gradient loops walk, as separate loops.
    auto rows_loops = [&](int l, double body) {
        if (l == 0) return loop(IN, body);
        return loop(H, body) + (l == c.skip ? loop(IN, body) : 0.0);
    };
    // nerf_layer_offset's loop, called about twice per layer and pass.
    const double offsets = 4 * (LH + 2) * loop(LH + 1);
    if (shape == TrainShape::Tile) {
        double tile = 1 + loop(T, loop(F)) + loop(T) + offsets; // samples, losses
        tile += loop(LH) + loop(LH);                            // the layer loops
        for (int l = 0; l < c.hidden_layers; ++l) {
            tile += loop(NV, loop(T)) + rows_loops(l, loop(NV, loop(T))) + loop(T, loop(NV));
            tile += loop(NV, loop(T)) + rows_loops(l, loop(NV, loop(T))); // bias, weights
            if (l > 0)
                tile += loop(H, 2 * loop(T) + loop(NV, loop(T))) + loop(T, loop(NV)); // deltas
        }
        tile += loop(T, loop(NV)) + loop(T) + loop(NV, loop(T)); // output layer
        return tile / T;
    }
    const double L = double(local), R = round;
    const double per_sample = ceil_div(R, L), per_unit = ceil_div(R * H, L),
                 per_out = ceil_div(H, L);
    double r = 1 + loop(per_sample, loop(F) + loop(IN)) + offsets; // samples
    r += loop(LH) + loop(LH);                                      // the layer loops
    for (int l = 0; l < c.hidden_layers; ++l) {
        r += loop(per_unit, rows_loops(l, 0));                                       // forward
        r += loop(per_out, loop(R)) + loop(ceil_div(c.layer_in(l) * H, L), loop(R)); // gradients
        if (l > 0) r += loop(per_unit, loop(NV));                                    // deltas
    }
    r += loop(per_sample, loop(NV)) + loop(R) + loop(R / T, loop(T)) + loop(per_out, loop(R));
    return r / R;
}

NerfStepLauncher::NerfStepLauncher(Runtime& runtime, const cl::Program& program,
                                   const NerfConfig& config, int batch,
                                   const TrainLaunchChoice& choice)
    : config_(config), batch_(static_cast<std::uint32_t>(batch)) {
    const ChunkJob job{"nerf_train_step", "nerf_train_step_group",
                       "the NeRF-MLP baseline (" + config.describe() + ")",
                       [config](std::uint32_t round) { return nerf_scratch_bytes(config, round); },
                       [config](TrainShape shape, std::size_t local, std::uint32_t round) {
                           return nerf_loop_iterations_per_position(config, shape, local, round);
                       }};
    kernel_ = plan_chunk_launch(runtime, program, batch_ / NOC_CHUNKS, job, choice, plan_);
}

void NerfStepLauncher::run(const NerfStepBuffers& b, std::uint32_t glyphs, NocTrainStep st) {
    if (glyphs == 0) return;
    st.batch = batch_;
    for_each_launch(plan_, batch_ / NOC_CHUNKS, st, [&](const NocTrainStep& one) {
        if (plan_.shape == TrainShape::Tile) {
            // launch-table: exempt (the tile shape train_work_groups chose: work-groups of one)
            kernel_.launch(cl::NDRange(NOC_CHUNKS, glyphs), cl::NDRange(1, 1), b.params,
                           b.gradients, b.pool, b.glyphs, one, b.losses);
        } else {
            kernel_.launch(
                cl::NDRange(plan_.local * NOC_CHUNKS, glyphs), cl::NDRange(plan_.local, 1),
                b.params, b.gradients, b.pool, b.glyphs, one, b.losses,
                cl::Local(plan_.round * 4 * sizeof(float)),
                cl::Local(nerf_group_scratch_floats(config_, plan_.round) * sizeof(float)));
        }
    });
}

} // namespace noc

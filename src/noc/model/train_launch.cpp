#include "noc/model/train_launch.hpp"

#include "noc/model/training_settings.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"
#include "noc/runtime/loop_limit.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

const char* train_shape_name(TrainShape shape) {
    return shape == TrainShape::Tile ? "tile" : "work-group";
}

namespace {

double ceil_div(double n, double d) {
    return std::ceil(n / d);
}

// Floats of the work-group shape's scratch beside the samples: the encodings, every hidden
// layer's activations, dout and the losses.
std::size_t scratch_floats(const ModelConfig& c, std::uint32_t round) {
    return round * (std::size_t(c.inputs()) + std::size_t(c.hidden_layers) * c.hidden + 2);
}

// __local bytes of the work-group shape for a round of `round` samples: the samples (float4),
// the scratch floats, and the texel feedback's tile list (round / NOC_TILE + 2 uints).
std::size_t scratch_bytes(const ModelConfig& c, std::uint32_t round) {
    return round * 4 * sizeof(float) + scratch_floats(c, round) * sizeof(float) +
           (round / NOC_TILE + 2) * sizeof(std::uint32_t);
}

} // namespace

std::size_t group_scratch_floats(const ModelConfig& c, std::uint32_t round) {
    return scratch_floats(c, round);
}

double train_loop_iterations_per_sample(const ModelConfig& c, TrainShape shape, std::size_t local,
                                        std::uint32_t round) {
    // Mirrors train.cl's and model.cl's loops, each counted with its trip count plus one.
    const double T = NOC_TILE, Lv = c.levels, F = c.features, IN = c.inputs(), H = c.hidden,
                 NV = c.hidden / 16.0;
    const double encode = 1 + Lv * 5 + Lv * (F * 4 + F + 1) + IN; // cells, encoding, copy
    if (shape == TrainShape::Tile) {
        double tile = 1 + T * encode + T; // samples, losses
        for (int l = 0; l < c.hidden_layers; ++l) {
            const double in = l == 0 ? IN : H;
            tile += NV * (1 + T) + in * (1 + NV * (1 + T)) + T * (1 + NV); // forward
            tile += NV * (1 + T) + in * (1 + NV * (1 + T));                // bias, weights
            tile += l == 0 ? in * (2 * T + 1 + NV * (1 + T))               // dx
                           : 3 * T * (1 + NV) + H * (1 + NV * (1 + T));
        }
        tile += 2 * T * (1 + NV) + T + NV * (1 + T); // output layer forward and backward
        tile += T * Lv * (1 + 4 * (F + 1));          // grid scatter
        return tile / T;
    }
    const double L = double(local), R = round;
    double r = 1 + ceil_div(R, L) * encode;
    for (int l = 0; l < c.hidden_layers; ++l) {
        const double in = l == 0 ? IN : H;
        r += ceil_div(R * H, L) * (in + 1);                            // forward
        r += ceil_div(H, L) * (R + 1) + ceil_div(in * H, L) * (R + 1); // bias, weights
        r += l == 0 ? ceil_div(R * IN, L) * (NV + 1) : ceil_div(R * H, L) * (H + 1); // deltas
    }
    r += ceil_div(R, L) * (NV + 1) + 3 * R + 1 + ceil_div(H, L) * (R + 1); // output layer
    r += ceil_div(IN, L) * R * 10;                                         // grid scatter
    return r / R;
}

ChunkJob model_chunk_job(const ModelConfig& config, const ChunkKernels& kernels) {
    return {kernels.tile, kernels.group, config.describe(),
            [config](std::uint32_t round) { return scratch_bytes(config, round); },
            [config, extra = kernels.extra_iterations](TrainShape shape, std::size_t local,
                                                       std::uint32_t round) {
                return train_loop_iterations_per_sample(config, shape, local, round) + extra;
            }};
}

Kernel plan_chunk_launch(Runtime& runtime, const cl::Program& program, std::uint32_t per,
                         const ChunkJob& job, const TrainLaunchChoice& choice,
                         TrainLaunchPlan& plan) {
    const DeviceInfo& d = runtime.info();
    const LaunchParams& lp = launch_params(d);
    const std::optional<TrainShape>& shape = choice.shape;
    Kernel kernel;
    plan = TrainLaunchPlan{};
    plan.shape = shape ? *shape : lp.train_work_groups ? TrainShape::WorkGroup : TrainShape::Tile;
    if (plan.shape == TrainShape::WorkGroup) {
        kernel = Kernel(runtime, program, job.group);
        plan.local =
            std::min({choice.local ? choice.local : lp.train_local, kernel.max_work_group(),
                      d.max_work_group ? d.max_work_group : std::size_t(1)});
        if (plan.local == 0) plan.local = 1;
        // The round: the table's, fewer samples where __local is short, a multiple of the tile.
        const std::uint64_t own = kernel.own_local_bytes();
        const std::uint64_t room = d.local_mem > own ? d.local_mem - own : 0;
        std::uint32_t round =
            choice.round ? choice.round : static_cast<std::uint32_t>(lp.train_round);
        round = std::max<std::uint32_t>(NOC_TILE, round / NOC_TILE * NOC_TILE);
        while (round > NOC_TILE && job.local_bytes(round) > room)
            round -= NOC_TILE;
        if (job.local_bytes(round) > room) {
            if (shape)
                throw Error(ErrorKind::NoDevice,
                            std::string(job.group) + " cannot run on OpenCL device '" + d.name +
                                "': a round of " + std::to_string(NOC_TILE) + " samples of " +
                                job.model + " needs " + std::to_string(job.local_bytes(NOC_TILE)) +
                                " bytes of local memory and the device has " +
                                std::to_string(room) + " left");
            plan.shape = TrainShape::Tile; // the tile shape needs no __local
        } else {
            const std::uint32_t whole = (per + NOC_TILE - 1) / NOC_TILE * NOC_TILE;
            plan.round = std::min(round, std::max<std::uint32_t>(NOC_TILE, whole));
            plan.local_bytes = job.local_bytes(plan.round);
        }
    }
    if (plan.shape == TrainShape::Tile) {
        kernel = Kernel(runtime, program, job.tile);
        plan.local = 1;
        plan.round = 0;
        plan.local_bytes = 0;
    }
    // The split: launches whose loops stay within half of the device's limit.
    plan.positions = per;
    auto unit = [&] { return plan.shape == TrainShape::Tile ? NOC_TILE : plan.round; };
    if (const std::uint64_t limit = loop_iteration_limit(runtime)) {
        const double budget = 0.5 * double(limit);
        auto per_unit = [&] {
            return unit() * job.iterations_per_position(plan.shape, plan.local, plan.round);
        };
        // A round's loops must fit in one launch: fewer samples per round where they do not.
        while (plan.shape == TrainShape::WorkGroup && plan.round > NOC_TILE &&
               per_unit() > budget) {
            plan.round -= NOC_TILE;
            plan.local_bytes = job.local_bytes(plan.round);
        }
        const double units = std::floor(budget / per_unit());
        if (units < 1) require_unlimited_loops(runtime, kernel.name());
        plan.positions = std::min<std::uint32_t>(per, static_cast<std::uint32_t>(units) * unit());
    }
    if (choice.positions)
        plan.positions =
            std::min(plan.positions, std::max(unit(), choice.positions / unit() * unit()));
    plan.positions = std::max<std::uint32_t>(plan.positions, 1);
    plan.launches = (per + plan.positions - 1) / plan.positions;
    return kernel;
}

void for_each_launch(const TrainLaunchPlan& plan, std::uint32_t per, NocTrainStep st,
                     const std::function<void(const NocTrainStep&)>& launch) {
    st.round = plan.round;
    for (std::uint32_t begin = 0; begin < per; begin += plan.positions) {
        st.chunk_begin = begin;
        st.chunk_end = std::min(per, begin + plan.positions);
        launch(st);
    }
}

TrainStepLauncher::TrainStepLauncher(Runtime& runtime, const cl::Program& program,
                                     const ModelConfig& config, int batch,
                                     const TrainLaunchChoice& choice)
    : config_(config), batch_(static_cast<std::uint32_t>(batch)) {
    kernel_ = plan_chunk_launch(runtime, program, batch_ / NOC_CHUNKS,
                                model_chunk_job(config, {"train_step", "train_step_group", 0.0}),
                                choice, plan_);
}

std::vector<NocGlyphInfo> glyph_step_info(const std::vector<std::uint32_t>& pool_info,
                                          const std::vector<std::uint32_t>& pixel_info,
                                          const std::vector<std::uint32_t>& seeds) {
    const std::size_t G = seeds.size();
    if (pool_info.size() != 4 * G || (!pixel_info.empty() && pixel_info.size() != 2 * G))
        throw Error(ErrorKind::InvalidArgument,
                    "training step: per-glyph pool (" + std::to_string(pool_info.size()) +
                        " values) and pixel (" + std::to_string(pixel_info.size()) +
                        " values) sections do not match " + std::to_string(G) + " glyphs");
    std::vector<NocGlyphInfo> info(G);
    for (std::size_t g = 0; g < G; ++g) {
        NocGlyphInfo& i = info[g];
        i.begin = pool_info[4 * g];
        i.n_centres = pool_info[4 * g + 1];
        i.n_near = pool_info[4 * g + 2];
        i.n_band = pool_info[4 * g + 3];
        i.pixel_begin = pixel_info.empty() ? 0u : pixel_info[2 * g];
        i.n_pixels = pixel_info.empty() ? 0u : pixel_info[2 * g + 1];
        i.seed = seeds[g];
        i.unused = 0;
    }
    return info;
}

void TrainStepLauncher::run(const TrainStepBuffers& b, std::uint32_t glyphs, NocTrainStep st) {
    if (glyphs == 0) return;
    st.batch = batch_;
    for_each_launch(plan_, batch_ / NOC_CHUNKS, st, [&](const NocTrainStep& one) {
        if (plan_.shape == TrainShape::Tile) {
            // launch-table: exempt (the tile shape train_work_groups chose: work-groups of one)
            kernel_.launch(cl::NDRange(NOC_CHUNKS, glyphs), cl::NDRange(1, 1), b.params,
                           b.transposed, b.directory, b.gradients, b.gradient_directory, b.pool,
                           b.pixels, b.glyphs, one, b.losses);
        } else {
            kernel_.launch(cl::NDRange(plan_.local * NOC_CHUNKS, glyphs),
                           cl::NDRange(plan_.local, 1), b.params, b.transposed, b.directory,
                           b.gradients, b.gradient_directory, b.pool, b.pixels, b.glyphs, one,
                           b.losses, cl::Local(plan_.round * 4 * sizeof(float)),
                           cl::Local(group_scratch_floats(config_, plan_.round) * sizeof(float)));
        }
    });
}

} // namespace noc

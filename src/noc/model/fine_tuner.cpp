#include "noc/model/fine_tuner.hpp"

#include "noc/model/model_program.hpp"
#include "noc/model/train_launch.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

namespace noc {

namespace {
// Texels per gradient chunk of a size×size grid (texel_feedback.cl's split).
std::uint32_t texels_per_chunk(int size) {
    return static_cast<std::uint32_t>((std::size_t(size) * size + NOC_CHUNKS - 1) / NOC_CHUNKS);
}
} // namespace

FineTuner::FineTuner(Runtime& rt, const ModelConfig& config,
                     const std::vector<std::vector<float>>& models, int size,
                     const AdamSettings& adam)
    : runtime_(&rt), config_(config), size_(size) {
    config_.validate();
    if (models.empty() || models.size() > 65536)
        throw Error(ErrorKind::InvalidArgument,
                    "fine-tuning: 1 to 65536 models, not " + std::to_string(models.size()));
    if (size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument,
                    "fine-tuning: grid size " + std::to_string(size) + " is outside 1..4096");
    const std::uint32_t G = static_cast<std::uint32_t>(models.size());
    const CacheBufferLayout layout(config_, G);
    std::vector<float> params(layout.total_floats(), 0.0f);
    for (std::uint32_t g = 0; g < G; ++g) {
        if (models[g].size() != config_.total_params())
            throw Error(ErrorKind::InvalidArgument, "fine-tuning: model " + std::to_string(g) +
                                                        " has " + std::to_string(models[g].size()) +
                                                        " parameters, the configuration " +
                                                        std::to_string(config_.total_params()));
        layout.scatter_model(g, models[g], params);
    }
    const std::string what = "the fine-tuning state of " + std::to_string(G) + " models";
    cl::Program prog = feedback_program(rt, config_);
    opt_ = ModelOptimizer(rt, prog, layout, params, adam, what);
    textures_ = device_buffer(rt, std::size_t(G) * size * size * sizeof(float),
                              "the textures of " + std::to_string(G) + " models being fine-tuned");
    forward_ = Kernel(rt, prog, "texel_forward");
    program_ = prog;
    backward(size_); // refused here, before any work, where the device cannot run it
}

void FineTuner::launch_forward(int size, const cl::Buffer& out) {
    // Small work-groups, as batch-fused inference uses: PoCL keeps a work-group's private
    // arrays (activations of NOC_TILE samples) on one thread's stack.
    const std::size_t local = launch_params(runtime_->info()).tile_mlp_local;
    const std::size_t tiles = (std::size_t(size) * size + NOC_TILE - 1) / NOC_TILE;
    const LaunchShape sh = forward_.shape(cl::NDRange(tiles, models()), cl::NDRange(local, 1));
    forward_.launch(sh.global, sh.local, opt_.params(), opt_.directory(),
                    static_cast<cl_uint>(size), out);
}

void FineTuner::forward() {
    launch_forward(size_, textures_);
}

std::vector<float> FineTuner::read_textures() const {
    return download<float>(*runtime_, textures_, std::size_t(models()) * size_ * size_,
                           "the fine-tuned textures");
}

void FineTuner::infer_into(int size, const cl::Buffer& out) {
    if (size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument,
                    "fine-tuning: grid size " + std::to_string(size) + " is outside 1..4096");
    launch_forward(size, out);
}

FineTuner::Backward& FineTuner::backward(int size) {
    auto it = backward_.find(size);
    if (it != backward_.end()) return it->second;
    // Its shape as training's: the scan for tiles with gradient adds about two loop iterations
    // per texel.
    Backward b;
    b.kernel =
        plan_chunk_launch(*runtime_, program_, texels_per_chunk(size),
                          model_chunk_job(config_, {"texel_backward", "texel_backward_group", 2.0}),
                          backward_choice_, b.plan);
    return backward_.emplace(size, b).first->second;
}

void FineTuner::accumulate(const cl::Buffer& dtex, int size) {
    if (size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument,
                    "fine-tuning: grid size " + std::to_string(size) + " is outside 1..4096");
    Backward& b = backward(size);
    const TrainLaunchPlan& p = b.plan;
    Kernel& k = b.kernel;
    for_each_launch(p, texels_per_chunk(size), NocTrainStep{}, [&](const NocTrainStep& st) {
        if (p.shape == TrainShape::Tile) {
            // launch-table: exempt (the tile shape train_work_groups chose: work-groups of one)
            k.launch(cl::NDRange(NOC_CHUNKS, models()), cl::NDRange(1, 1), opt_.params(),
                     opt_.transposed(), opt_.directory(), opt_.gradients(),
                     opt_.gradient_directory(), dtex, static_cast<cl_uint>(size), st);
        } else {
            k.launch(cl::NDRange(p.local * NOC_CHUNKS, models()), cl::NDRange(p.local, 1),
                     opt_.params(), opt_.transposed(), opt_.directory(), opt_.gradients(),
                     opt_.gradient_directory(), dtex, static_cast<cl_uint>(size), st,
                     cl::Local(p.round * 4 * sizeof(float)),
                     cl::Local(group_scratch_floats(config_, p.round) * sizeof(float)),
                     cl::Local((p.round / NOC_TILE + 2) * sizeof(cl_uint)));
        }
    });
}

void FineTuner::choose_backward_launch(const TrainLaunchChoice& choice) {
    backward_choice_ = choice;
    backward_.clear();
    backward(size_);
}

void FineTuner::apply(double lr) {
    opt_.apply(lr);
}

void FineTuner::step(const cl::Buffer& dtex, double lr) {
    accumulate(dtex, size_);
    apply(lr);
}

std::vector<float> FineTuner::gradient(const cl::Buffer& dtex, std::uint32_t m) {
    if (m >= models())
        throw Error(ErrorKind::InvalidArgument, "fine-tuning: no model " + std::to_string(m));
    Runtime& rt = *runtime_;
    accumulate(dtex, size_);
    const CacheBufferLayout& glayout = opt_.gradient_layout();
    std::vector<float> blocks =
        download<float>(rt, opt_.gradients(), glayout.total_floats(), "fine-tuning gradients");
    fill_zero(rt, opt_.gradients(), glayout.total_bytes(), "fine-tuning gradients");
    std::vector<float> sum(config_.total_params(), 0.0f);
    for (int c = 0; c < NOC_CHUNKS; ++c) {
        std::vector<float> b = glayout.gather_model(m * NOC_CHUNKS + c, blocks);
        for (std::size_t i = 0; i < sum.size(); ++i)
            sum[i] += b[i];
    }
    return sum;
}

std::vector<float> FineTuner::read_model(std::uint32_t m) const {
    if (m >= models())
        throw Error(ErrorKind::InvalidArgument, "fine-tuning: no model " + std::to_string(m));
    return opt_.layout().gather_model(m, opt_.read_params("the fine-tuned parameters"));
}

} // namespace noc

#include "noc/model/fine_tuner.hpp"

#include "noc/model/model_program.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"
#include "noc/runtime/loop_limit.hpp"

#include <cmath>

namespace noc {

FineTuner::FineTuner(Runtime& rt, const ModelConfig& config,
                     const std::vector<std::vector<float>>& models, int size,
                     const AdamSettings& adam)
    : runtime_(&rt), config_(config), size_(size), adam_(adam) {
    config_.validate();
    if (models.empty() || models.size() > 65536)
        throw Error(ErrorKind::InvalidArgument,
                    "fine-tuning: 1 to 65536 models, not " + std::to_string(models.size()));
    if (size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument,
                    "fine-tuning: grid size " + std::to_string(size) + " is outside 1..4096");
    // A texel_backward work-item runs a whole chunk of the grid's texels.
    require_unlimited_loops(rt, "texel_backward");
    const std::uint32_t G = static_cast<std::uint32_t>(models.size());
    layout_ = CacheBufferLayout(config_, G);
    glayout_ = CacheBufferLayout(config_, G * static_cast<std::uint32_t>(NOC_CHUNKS));
    std::vector<float> params(layout_.total_floats(), 0.0f);
    for (std::uint32_t g = 0; g < G; ++g) {
        if (models[g].size() != config_.total_params())
            throw Error(ErrorKind::InvalidArgument, "fine-tuning: model " + std::to_string(g) +
                                                        " has " + std::to_string(models[g].size()) +
                                                        " parameters, the configuration " +
                                                        std::to_string(config_.total_params()));
        layout_.scatter_model(g, models[g], params);
    }
    std::vector<std::uint32_t> dir = layout_.directory(), gdir = glayout_.directory();
    components_ = static_cast<std::uint32_t>(dir.size() / 3);
    const std::string what = "the fine-tuning state of " + std::to_string(G) + " models";
    const std::size_t bytes = params.size() * sizeof(float);
    params_ = upload(rt, params, what, Access::ReadWrite);
    transposed_ = upload(rt, layout_.transposed_weights(params), what, Access::ReadWrite);
    m_ = device_buffer(rt, bytes, what);
    v_ = device_buffer(rt, bytes, what);
    grad_ = device_buffer(rt, glayout_.total_bytes(), what);
    fill_zero(rt, m_, bytes, what);
    fill_zero(rt, v_, bytes, what);
    fill_zero(rt, grad_, glayout_.total_bytes(), what);
    dir_ = upload(rt, dir, what);
    gdir_ = upload(rt, gdir, what);
    textures_ = device_buffer(rt, std::size_t(G) * size * size * sizeof(float),
                              "the textures of " + std::to_string(G) + " models being fine-tuned");
    cl::Program prog = feedback_program(rt, config_);
    forward_ = Kernel(rt, prog, "texel_forward");
    backward_ = Kernel(rt, prog, "texel_backward");
    adam_step_ = Kernel(rt, prog, "adam_step");
}

void FineTuner::launch_forward(int size, const cl::Buffer& out) {
    // Small work-groups, as batch-fused inference uses: PoCL keeps a work-group's private
    // arrays (activations of NOC_TILE samples) on one thread's stack.
    const std::size_t local = launch_params(runtime_->info()).bfi_local;
    const std::size_t tiles = (std::size_t(size) * size + NOC_TILE - 1) / NOC_TILE;
    forward_.launch(cl::NDRange(round_up(tiles, local), models()), cl::NDRange(local, 1), params_,
                    dir_, static_cast<cl_uint>(size), out);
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

void FineTuner::accumulate(const cl::Buffer& dtex, int size) {
    backward_.launch(cl::NDRange(NOC_CHUNKS, models()), cl::NDRange(1, 1), params_, transposed_,
                     dir_, grad_, gdir_, static_cast<cl_uint>(size), dtex);
}

void FineTuner::apply(double lr) {
    ++steps_;
    const std::size_t local = launch_params(runtime_->info()).adam_local;
    adam_step_.launch(cl::NDRange(round_up(layout_.total_floats(), local)), cl::NDRange(local),
                      params_, transposed_, m_, v_, grad_, dir_, gdir_, components_, models(),
                      static_cast<float>(lr), static_cast<float>(adam_.beta1),
                      static_cast<float>(adam_.beta2), static_cast<float>(adam_.eps),
                      static_cast<float>(1 - std::pow(adam_.beta1, steps_)),
                      static_cast<float>(1 - std::pow(adam_.beta2, steps_)));
}

void FineTuner::step(const cl::Buffer& dtex, double lr) {
    accumulate(dtex, size_);
    apply(lr);
}

std::vector<float> FineTuner::gradient(const cl::Buffer& dtex, std::uint32_t m) {
    if (m >= models())
        throw Error(ErrorKind::InvalidArgument, "fine-tuning: no model " + std::to_string(m));
    Runtime& rt = *runtime_;
    backward_.launch(cl::NDRange(NOC_CHUNKS, models()), cl::NDRange(1, 1), params_, transposed_,
                     dir_, grad_, gdir_, static_cast<cl_uint>(size_), dtex);
    std::vector<float> blocks =
        download<float>(rt, grad_, glayout_.total_floats(), "fine-tuning gradients");
    fill_zero(rt, grad_, glayout_.total_bytes(), "fine-tuning gradients");
    std::vector<float> sum(config_.total_params(), 0.0f);
    for (int c = 0; c < NOC_CHUNKS; ++c) {
        std::vector<float> b = glayout_.gather_model(m * NOC_CHUNKS + c, blocks);
        for (std::size_t i = 0; i < sum.size(); ++i)
            sum[i] += b[i];
    }
    return sum;
}

std::vector<float> FineTuner::read_model(std::uint32_t m) const {
    if (m >= models())
        throw Error(ErrorKind::InvalidArgument, "fine-tuning: no model " + std::to_string(m));
    std::vector<float> all =
        download<float>(*runtime_, params_, layout_.total_floats(), "the fine-tuned parameters");
    return layout_.gather_model(m, all);
}

} // namespace noc

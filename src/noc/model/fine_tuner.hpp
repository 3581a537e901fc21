#pragma once
// Fine-tuning of G NOC models from a gradient per texel (image-space feedback, docs/design.md
// "Edit feedback"): the models' parameters in one cache-buffer-layout buffer on the device with
// their Adam state; forward() infers their textures on a size×size grid with every texel through
// the network, step() takes d(loss)/d(texel) and applies one Adam step through the trainer's
// gradient blocks and adam_step. Deterministic (no atomics); a model's result does not depend on
// the others.
#include "noc/export/noc_core_export.h"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_optimizer.hpp"
#include "noc/model/train_launch.hpp"
#include "noc/model/training_settings.hpp"
#include "noc/runtime/launch.hpp"

#include <cstdint>
#include <map>
#include <vector>

namespace noc {

class NOC_CORE_EXPORT FineTuner {
  public:
    // models: packed parameters (ModelConfig::total_params floats each).
    FineTuner(Runtime& runtime, const ModelConfig& config,
              const std::vector<std::vector<float>>& models, int size,
              const AdamSettings& adam = {});

    int size() const { return size_; }
    std::uint32_t models() const { return opt_.models(); }
    int steps() const { return opt_.steps(); }

    // Infers every model's texture (clamped to [0, 1]) into textures(): models × size² floats,
    // top row first.
    void forward();
    const cl::Buffer& textures() const { return textures_; }
    std::vector<float> read_textures() const;

    // One Adam step with learning rate lr from dtex (models × size² floats on the device).
    void step(const cl::Buffer& dtex, double lr);
    // The same in parts: gradients from texels of any grid, added up, then one Adam step.
    // infer_into(size, out): the textures on a size×size grid into `out`, enqueued.
    void infer_into(int size, const cl::Buffer& out);
    void accumulate(const cl::Buffer& dtex, int size);
    void apply(double lr);
    // d(loss)/d(params) of model m for dtex, packed, without a step (tests, benchmarks).
    std::vector<float> gradient(const cl::Buffer& dtex, std::uint32_t m);

    // texel_backward's launch as `choice` says rather than the launch table (tests compare the
    // shapes: the gradients are bit-identical).
    void choose_backward_launch(const TrainLaunchChoice& choice);
    const TrainLaunchPlan& backward_plan(int size) { return backward(size).plan; }

    // The packed parameters of model m.
    std::vector<float> read_model(std::uint32_t m) const;

  private:
    void launch_forward(int size, const cl::Buffer& out);
    Runtime* runtime_;
    ModelConfig config_;
    int size_;
    ModelOptimizer opt_; // the parameters, gradient blocks and Adam
    cl::Buffer textures_;
    Kernel forward_;
    cl::Program program_;
    // texel_backward's launch per grid size (model/train_launch.hpp): an edit feeds back at two.
    struct Backward {
        Kernel kernel;
        TrainLaunchPlan plan;
    };
    std::map<int, Backward> backward_;
    Backward& backward(int size);
    TrainLaunchChoice backward_choice_;
};

} // namespace noc

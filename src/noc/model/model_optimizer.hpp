#pragma once
// The device state every optimiser of NOC models needs (the bake's Trainer and the edits'
// FineTuner): G models' parameters in the cache buffer layout with the transposed copy the
// backward passes read, NOC_CHUNKS gradient blocks per model (laid out like G * NOC_CHUNKS models,
// each written by one work-item so the sums need no float atomics), the layouts' directories, and
// Adam over them (adam_step, model/train.cl).
#include "noc/export/noc_core_export.h"
#include "noc/model/adam_state.hpp"
#include "noc/model/cache_buffer_layout.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

class NOC_CORE_EXPORT ModelOptimizer {
  public:
    ModelOptimizer() = default;
    // `params`: G models in `layout` (of G models); `program` holds adam_step.
    ModelOptimizer(Runtime& runtime, const cl::Program& program, const CacheBufferLayout& layout,
                   const std::vector<float>& params, const AdamSettings& adam,
                   const std::string& what);

    const CacheBufferLayout& layout() const { return layout_; }
    const CacheBufferLayout& gradient_layout() const { return glayout_; }
    std::uint32_t models() const { return layout_.models(); }
    int steps() const { return moments_.steps(); }
    const cl::Buffer& params() const { return params_; }
    const cl::Buffer& transposed() const { return transposed_; }
    const cl::Buffer& gradients() const { return gradients_; }
    const cl::Buffer& directory() const { return dir_; }
    const cl::Buffer& gradient_directory() const { return gdir_; }

    // Sums each model's gradient blocks in a fixed order, zeroes them, and takes one Adam step
    // at learning rate lr (the transposed copy kept in step).
    void apply(double lr);
    // Every model's packed parameters, as laid out (layout().total_floats() floats).
    std::vector<float> read_params(const std::string& what) const;

  private:
    Runtime* runtime_ = nullptr;
    CacheBufferLayout layout_, glayout_;
    std::uint32_t components_ = 0;
    cl::Buffer params_, transposed_, gradients_, dir_, gdir_;
    AdamMoments moments_;
    Kernel adam_step_;
};

} // namespace noc

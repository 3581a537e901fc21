#pragma once
// Adam's state on the device, written once for every optimiser of noc (the bake's Trainer, the
// FineTuner of edits, the edit's texels, the NeRF-MLP and Gaussian baselines): the two moment
// buffers, the step count and the scalars each step's kernel takes (the contract's NocAdamStep),
// and for models whose gradients come in blocks (one per work-item that accumulated them, so no
// float atomics are needed) the flat layout's block sum and update (adam_flat_step). The update
// itself is kernels/model/adam.cl's noc_adam_update; its twin is ref_adam_step.
#include "noc/export/noc_core_export.h"
#include "noc/model/training_settings.hpp"
#include "noc/runtime/kernel_contract.h"
#include "noc/runtime/launch.hpp"

#include <cstddef>
#include <string>

namespace noc {

// The scalars of Adam's step `step` (1-based) at learning rate lr: the float values every Adam
// kernel uses (bias corrections 1 - beta^step computed in double, then rounded once).
NOC_CORE_EXPORT NocAdamStep adam_step_scalars(const AdamSettings& adam, int step, double lr);

class NOC_CORE_EXPORT AdamMoments {
  public:
    AdamMoments() = default;
    // Zeroed moments for `floats` parameters; `what` names them in errors.
    AdamMoments(Runtime& runtime, std::size_t floats, const AdamSettings& adam,
                const std::string& what);
    const cl::Buffer& m() const { return m_; }
    const cl::Buffer& v() const { return v_; }
    std::size_t floats() const { return floats_; }
    int steps() const { return steps_; }
    // Counts one more step and returns its scalars at learning rate lr.
    NocAdamStep next(double lr);

  private:
    cl::Buffer m_, v_;
    std::size_t floats_ = 0;
    AdamSettings adam_;
    int steps_ = 0;
};

// Adam over `models` flat blocks of `per_model` parameters whose gradients arrive in `chunks`
// blocks per model (gradients()[(model * chunks + k) * per_model + j]); apply() sums them in a
// fixed order, zeroes them and updates the parameters (adam_flat_step of `program`, which must
// hold model/adam.cl).
class NOC_CORE_EXPORT FlatAdam {
  public:
    FlatAdam(Runtime& runtime, const cl::Program& program, const cl::Buffer& params,
             std::size_t per_model, std::size_t models, std::size_t chunks,
             const AdamSettings& adam, const std::string& what);
    const cl::Buffer& gradients() const { return gradients_; }
    int steps() const { return moments_.steps(); }
    void apply(double lr);

  private:
    Runtime* runtime_;
    cl::Buffer params_, gradients_;
    std::size_t per_model_, models_, chunks_;
    AdamMoments moments_;
    Kernel kernel_;
};

} // namespace noc

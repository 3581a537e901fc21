#include "noc/model/adam_state.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/launch_params.hpp"

#include <cmath>

namespace noc {

NocAdamStep adam_step_scalars(const AdamSettings& a, int step, double lr) {
    NocAdamStep s{};
    s.lr = static_cast<float>(lr);
    s.beta1 = static_cast<float>(a.beta1);
    s.beta2 = static_cast<float>(a.beta2);
    s.eps = static_cast<float>(a.eps);
    s.bias1 = static_cast<float>(1 - std::pow(a.beta1, step));
    s.bias2 = static_cast<float>(1 - std::pow(a.beta2, step));
    return s;
}

AdamMoments::AdamMoments(Runtime& rt, std::size_t floats, const AdamSettings& adam,
                         const std::string& what)
    : floats_(floats), adam_(adam) {
    const std::size_t bytes = floats * sizeof(float);
    m_ = device_buffer(rt, bytes, what);
    v_ = device_buffer(rt, bytes, what);
    fill_zero(rt, m_, bytes, what);
    fill_zero(rt, v_, bytes, what);
}

NocAdamStep AdamMoments::next(double lr) {
    return adam_step_scalars(adam_, ++steps_, lr);
}

FlatAdam::FlatAdam(Runtime& rt, const cl::Program& program, const cl::Buffer& params,
                   std::size_t per_model, std::size_t models, std::size_t chunks,
                   const AdamSettings& adam, const std::string& what)
    : runtime_(&rt), params_(params), per_model_(per_model), models_(models), chunks_(chunks),
      moments_(rt, per_model * models, adam, what), kernel_(rt, program, "adam_flat_step") {
    const std::size_t bytes = per_model * models * chunks * sizeof(float);
    gradients_ = device_buffer(rt, bytes, what);
    fill_zero(rt, gradients_, bytes, what);
}

void FlatAdam::apply(double lr) {
    const std::size_t local = launch_params(runtime_->info()).adam_local;
    kernel_.launch(cl::NDRange(round_up(per_model_ * models_, local)), cl::NDRange(local), params_,
                   moments_.m(), moments_.v(), gradients_, static_cast<cl_uint>(per_model_),
                   static_cast<cl_uint>(models_), static_cast<cl_uint>(chunks_), moments_.next(lr));
}

} // namespace noc

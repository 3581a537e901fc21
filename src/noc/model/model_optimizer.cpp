#include "noc/model/model_optimizer.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

namespace noc {

ModelOptimizer::ModelOptimizer(Runtime& rt, const cl::Program& program,
                               const CacheBufferLayout& layout, const std::vector<float>& params,
                               const AdamSettings& adam, const std::string& what)
    : runtime_(&rt), layout_(layout),
      glayout_(layout.config(), layout.models() * static_cast<std::uint32_t>(NOC_CHUNKS)),
      moments_(rt, layout.total_floats(), adam, what), adam_step_(rt, program, "adam_step") {
    if (params.size() != layout_.total_floats())
        throw Error(ErrorKind::InvalidArgument, what + ": " + std::to_string(params.size()) +
                                                    " parameters for a layout of " +
                                                    std::to_string(layout_.total_floats()));
    const std::vector<std::uint32_t> dir = layout_.directory(), gdir = glayout_.directory();
    components_ = static_cast<std::uint32_t>(dir.size() / 3);
    params_ = upload(rt, params, what, Access::ReadWrite);
    transposed_ = upload(rt, layout_.transposed_weights(params), what, Access::ReadWrite);
    gradients_ = device_buffer(rt, glayout_.total_bytes(), what);
    fill_zero(rt, gradients_, glayout_.total_bytes(), what);
    dir_ = upload(rt, dir, what);
    gdir_ = upload(rt, gdir, what);
}

void ModelOptimizer::apply(double lr) {
    const std::size_t local = launch_params(runtime_->info()).adam_local;
    adam_step_.launch(cl::NDRange(round_up(layout_.total_floats(), local)), cl::NDRange(local),
                      params_, transposed_, moments_.m(), moments_.v(), gradients_, dir_, gdir_,
                      components_, models(), moments_.next(lr));
}

std::vector<float> ModelOptimizer::read_params(const std::string& what) const {
    return download<float>(*runtime_, params_, layout_.total_floats(), what);
}

} // namespace noc

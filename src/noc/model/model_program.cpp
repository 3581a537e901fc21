#include "noc/model/model_program.hpp"

namespace noc {

std::string model_build_options(const ModelConfig& config) {
    return config.to_defines();
}

cl::Program training_program(Runtime& runtime, const ModelConfig& config) {
    return runtime.program({"model/model.cl", "model/train.cl"}, model_build_options(config));
}

} // namespace noc

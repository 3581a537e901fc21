#include "noc/model/model_program.hpp"

namespace noc {

std::string model_build_options(const ModelConfig& config) {
    return config.to_defines();
}

cl::Program training_program(Runtime& runtime, const ModelConfig& config) {
    return build_program(runtime,
                         {"model/smooth_l1.cl", "model/adam.cl", "model/batch_samples.cl",
                          "model/vector_sum.cl", "model/model.cl", "model/train.cl"},
                         model_build_options(config));
}

cl::Program feedback_program(Runtime& runtime, const ModelConfig& config) {
    return build_program(runtime,
                         {"model/smooth_l1.cl", "model/adam.cl", "model/batch_samples.cl",
                          "model/vector_sum.cl", "model/model.cl", "model/train.cl",
                          "model/texel_feedback.cl"},
                         model_build_options(config));
}

} // namespace noc

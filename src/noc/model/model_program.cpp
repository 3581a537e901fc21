#include "noc/model/model_program.hpp"

namespace noc {

std::string model_build_options(const ModelConfig& config) {
    return config.to_defines();
}

std::vector<std::string> training_sources() {
    return {"model/smooth_l1.cl",   "model/adam.cl",       "model/batch_samples.cl",
            "model/train_chunk.cl", "model/vector_sum.cl", "model/model.cl",
            "model/train.cl"};
}

std::vector<std::string> feedback_sources() {
    std::vector<std::string> s = training_sources();
    s.push_back("model/texel_feedback.cl");
    return s;
}

cl::Program training_program(Runtime& runtime, const ModelConfig& config) {
    return build_program(runtime, training_sources(), model_build_options(config));
}

cl::Program feedback_program(Runtime& runtime, const ModelConfig& config) {
    return build_program(runtime, feedback_sources(), model_build_options(config));
}

} // namespace noc

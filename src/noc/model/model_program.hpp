#pragma once
// The OpenCL programs of the NOC model: kernels/model/model.cl (the encoding and MLP as inline
// functions) built with a configuration's defines, plus kernels/model/train.cl for training.
#include "noc/export/noc_core_export.h"
#include "noc/model/model_config.hpp"
#include "noc/runtime/runtime_cl.hpp"

#include <string>
#include <vector>

namespace noc {

// The build options of every program that includes model.cl (the configuration as defines).
NOC_CORE_EXPORT std::string model_build_options(const ModelConfig& config);

// The kernel files of each program, in build order (offline compiles list them too).
NOC_CORE_EXPORT std::vector<std::string> training_sources();
NOC_CORE_EXPORT std::vector<std::string> feedback_sources();

// model.cl + train.cl (train_step, adam_step), built once per runtime and configuration.
NOC_CORE_EXPORT cl::Program training_program(Runtime& runtime, const ModelConfig& config);
// training_program + kernels/model/texel_feedback.cl (texel_forward, texel_backward).
NOC_CORE_EXPORT cl::Program feedback_program(Runtime& runtime, const ModelConfig& config);

} // namespace noc

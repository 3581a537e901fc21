#pragma once
// The plain C++ twin of batch-fused inference: one model's size×size texture (top row first),
// band texels from the double-precision network at the texel centres, interior 1, exterior 0.
#include "noc/export/noc_base_export.h"
#include "noc/model/model_config.hpp"

#include <cstdint>
#include <vector>

namespace noc {

NOC_BASE_EXPORT std::vector<float> reference_texture(const ModelConfig& config,
                                                     const std::vector<float>& model,
                                                     const std::vector<std::uint8_t>& mask,
                                                     int size);

} // namespace noc

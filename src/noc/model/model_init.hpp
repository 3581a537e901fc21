#pragma once
// Seeded initial parameters of one model (packed order), identical on every device and
// standard library: grid features uniform in ±1e-4 (instant-ngp), weights He-uniform
// (±sqrt(6 / fan_in)) for ReLU layers and ±sqrt(3 / fan_in) for the linear output, hidden
// biases 0 and the output bias 0.5 (the outline value of the normalised SDF).
#include "noc/export/noc_base_export.h"
#include "noc/model/model_config.hpp"
#include "noc/runtime/random.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// The seed of one glyph's model from the run's seed and a per-glyph key (its codepoint), so a
// glyph trains the same whichever glyphs share its batch.
NOC_BASE_EXPORT std::uint64_t glyph_seed(std::uint64_t seed, std::uint32_t key);

NOC_BASE_EXPORT std::vector<float> init_model(const ModelConfig& config, std::uint64_t seed);

} // namespace noc

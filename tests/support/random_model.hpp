#pragma once
// The one random-model helper of the tests and benchmarks: seeded initial parameters
// (model_init.hpp) with grid features drawn uniform in ±grid_scale, so every input of the
// network matters (the initial ±1e-4 makes the encoding all but constant).
#include "noc/model/model_config.hpp"

#include <cstdint>
#include <vector>

namespace noc::test {

std::vector<float> random_model(const ModelConfig& config, std::uint64_t seed,
                                double grid_scale = 1.0);

} // namespace noc::test

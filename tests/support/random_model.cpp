#include "support/random_model.hpp"

#include "noc/model/model_init.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/runtime/random.hpp"

namespace noc::test {

std::vector<float> random_model(const ModelConfig& config, std::uint64_t seed, double grid_scale) {
    std::vector<float> p = init_model(config, seed);
    SplitMix64 r(seed ^ 0xA5A5A5A5ull);
    for (std::size_t i = 0; i < packed_grid_offset(config, config.levels); ++i)
        p[i] = static_cast<float>(grid_scale * (2 * r.uniform() - 1));
    return p;
}

} // namespace noc::test

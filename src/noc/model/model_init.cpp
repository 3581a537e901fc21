#include "noc/model/model_init.hpp"

#include "noc/model/model_reference.hpp"

#include <cmath>

namespace noc {

std::uint64_t glyph_seed(std::uint64_t seed, std::uint32_t key) {
    SplitMix64 r(seed ^ (static_cast<std::uint64_t>(key) * 0xD1B54A32D192ED03ull));
    r.next();
    return r.next();
}

std::vector<float> init_model(const ModelConfig& c, std::uint64_t seed) {
    c.validate();
    SplitMix64 rng(seed);
    std::vector<float> p(c.total_params(), 0.0f);
    auto uni = [&](double bound) { return static_cast<float>((2 * rng.uniform() - 1) * bound); };
    for (int l = 0; l < c.levels; ++l) {
        std::size_t o = packed_grid_offset(c, l);
        for (std::uint32_t i = 0; i < c.grid_params(l); ++i)
            p[o + i] = uni(1e-4);
    }
    for (int l = 0; l < c.layer_count(); ++l) {
        int in = c.layer_in(l), out = c.layer_out(l);
        bool last = l == c.hidden_layers;
        double bound = std::sqrt((last ? 3.0 : 6.0) / in);
        std::size_t o = packed_layer_offset(c, l);
        for (int i = 0; i < in * out; ++i)
            p[o + static_cast<std::size_t>(i)] = uni(bound);
        if (last) p[o + static_cast<std::size_t>(in * out)] = 0.5f;
    }
    return p;
}

} // namespace noc

#include "support/workloads.hpp"

#include "noc/render/rasterizer.hpp"
#include "noc/runtime/random.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include <cmath>

namespace noc::workload {

namespace {
double mlp_macs(const ModelConfig& c) {
    double macs = 0;
    for (int l = 0; l < c.layer_count(); ++l)
        macs += double(c.layer_in(l)) * c.layer_out(l);
    return macs;
}
} // namespace

double train_flop_per_sample(const ModelConfig& c) {
    return 6.0 * mlp_macs(c) + 2.0 * c.levels * c.features * 4 * 2;
}

double bfi_flop_per_band_texel(const ModelConfig& c) {
    return 2.0 * mlp_macs(c) + 2.0 * c.levels * c.features * 4;
}

BfiModels bfi_models(Runtime& rt, std::uint32_t models, std::uint32_t distinct) {
    BfiModels m;
    m.models = models;
    std::vector<PreparedGlyph> glyphs = test::dataset_glyphs("Arimo-Regular.ttf");
    std::vector<SdfGrid> grids = test::exact_grids(rt, glyphs, m.size);
    m.masks.reserve(std::size_t(models) * m.size * m.size);
    for (std::uint32_t i = 0; i < models; ++i) {
        const std::vector<std::uint8_t>& g = grids[i % grids.size()].mask;
        m.masks.insert(m.masks.end(), g.begin(), g.end());
    }
    for (std::uint32_t i = 0; i < std::max<std::uint32_t>(1, distinct); ++i)
        m.params.push_back(test::random_model(m.config, 7 + i));
    return m;
}

Shape crossing_polygon(int points, std::uint64_t seed) {
    SplitMix64 r(seed);
    std::vector<Vec2> pts;
    for (int i = 0; i < points; ++i) {
        double a = 2 * M_PI * r.uniform(), rad = 20 + 8 * r.uniform();
        pts.push_back({32 + rad * std::cos(a), 32 + rad * std::sin(a)});
    }
    Shape s;
    add_polygon(s, pts);
    return s;
}

double raster_covered_pixels(const Scene& sc) {
    double covered = 0;
    for (const GlyphInstance& g : sc.instances)
        covered += double(g.size) * g.size;
    return covered;
}

double raster_bytes_per_frame(const Scene& sc, std::uint64_t pairs) {
    return double(sc.width) * sc.height * 4 + double(pairs) * kRasterTile * kRasterTile * 4 +
           raster_covered_pixels(sc) * 16 + double(sc.instances.size()) * 52;
}

} // namespace noc::workload

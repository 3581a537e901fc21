// Training samples of real glyphs: section layout, the centres against the grid, positions
// against the band mask and every target against the C++ signed distance.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/training_samples.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_reference.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace noc;

namespace {

constexpr int kSize = 64;
constexpr double kSpread = 4.0;

struct Fixture {
    std::vector<PreparedGlyph> glyphs;
    std::vector<const PreparedShape*> shapes;
    SdfSampler sampler{test::runtime()};
    DeviceShapes device;
    std::vector<SdfGrid> grids;
    SampleSettings settings;

    Fixture() {
        // A plain closed curve and a script glyph with self-overlapping strokes.
        glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'o'});
        for (PreparedGlyph& g : test::prepared_glyphs("DancingScript-Regular.ttf", {U'g'}))
            glyphs.push_back(std::move(g));
        shapes = test::shapes_of(glyphs);
        device = sampler.upload(shapes);
        grids = sampler.sample_grids(device, kSize, kSpread);
        // Fewer than the defaults keeps the C++ reference quick.
        settings.near = 3000;
        settings.band = 2000;
    }
    TrainingSamples build(const std::vector<std::uint64_t>& seeds) {
        return build_training_samples(sampler, device, shapes, grids, kSpread, seeds, settings);
    }
};

struct Sample {
    float x, y, sdf, pad;
};

Sample sample_at(const TrainingSamples& t, std::size_t i) {
    return {t.samples[4 * i], t.samples[4 * i + 1], t.samples[4 * i + 2], t.samples[4 * i + 3]};
}

// Whether any texel within `eps` texels of (x, y) (texel units, y up) is a band texel: a
// float position may round onto the neighbouring texel's edge.
bool in_band_texel(const SdfGrid& grid, double x, double y, double eps) {
    for (double dx : {-eps, 0.0, eps})
        for (double dy : {-eps, 0.0, eps}) {
            int col = static_cast<int>(std::floor(x + dx));
            int row = grid.size - 1 - static_cast<int>(std::floor(y + dy));
            if (col < 0 || row < 0 || col >= grid.size || row >= grid.size) continue;
            std::size_t i = static_cast<std::size_t>(row) * std::size_t(grid.size) +
                            static_cast<std::size_t>(col);
            if (grid.mask[i] == mask_byte(MaskState::Band)) return true;
        }
    return false;
}

} // namespace

TEST_CASE("training samples are laid out in three sections per glyph", "[model][samples]") {
    Fixture f;
    TrainingSamples t = f.build({11, 22});
    REQUIRE(t.info.size() == 4 * f.glyphs.size());
    std::uint32_t next = 0;
    for (std::size_t g = 0; g < f.glyphs.size(); ++g) {
        INFO("glyph " << g);
        std::uint32_t first = t.info[4 * g], nc = t.info[4 * g + 1], nn = t.info[4 * g + 2],
                      nb = t.info[4 * g + 3];
        CHECK(first == next); // back to back, no gaps
        next = first + nc + nn + nb;
        CHECK(nc > 0);
        CHECK(nn > 0);
        CHECK(nn <= std::uint32_t(f.settings.near));
        CHECK(nb <= std::uint32_t(f.settings.band));
        // Almost every near point lies within the band, and every band point is kept.
        CHECK(nn > std::uint32_t(f.settings.near) / 2);
        CHECK(nb > std::uint32_t(f.settings.band) * 9 / 10);
    }
    CHECK(t.samples.size() == 4 * std::size_t(next));
}

TEST_CASE("the centres section is every band texel centre of the grid", "[model][samples]") {
    Fixture f;
    TrainingSamples t = f.build({11, 22});
    for (std::size_t g = 0; g < f.glyphs.size(); ++g) {
        INFO("glyph " << g);
        const SdfGrid& grid = f.grids[g];
        std::size_t at = t.info[4 * g];
        std::uint32_t band_texels = 0;
        for (int row = 0; row < kSize; ++row)
            for (int col = 0; col < kSize; ++col) {
                std::size_t i = std::size_t(row) * kSize + std::size_t(col);
                if (grid.mask[i] != mask_byte(MaskState::Band)) continue;
                ++band_texels;
                REQUIRE(at < t.info[4 * g] + t.info[4 * g + 1]);
                Sample s = sample_at(t, at++);
                CHECK(s.x == float((col + 0.5) / kSize));
                CHECK(s.y == float((kSize - row - 0.5) / kSize));
                CHECK(s.sdf == grid.sdf[i]);
                CHECK(s.pad == 0.0f);
            }
        CHECK(t.info[4 * g + 1] == band_texels);
    }
}

TEST_CASE("training sample targets are the exact normalised distances", "[model][samples]") {
    Fixture f;
    TrainingSamples t = f.build({11, 22});
    for (std::size_t g = 0; g < f.glyphs.size(); ++g) {
        INFO("glyph " << g);
        const PreparedShape& shape = *f.shapes[g];
        const SdfGrid& grid = f.grids[g];
        std::uint32_t first = t.info[4 * g], nc = t.info[4 * g + 1], nn = t.info[4 * g + 2],
                      nb = t.info[4 * g + 3];
        std::size_t worst = 0, close_to_outline = 0;
        double worst_error = 0;
        for (std::uint32_t i = first; i < first + nc + nn + nb; ++i) {
            Sample s = sample_at(t, i);
            Vec2 p{double(s.x) * kSize, double(s.y) * kSize};
            bool near = i >= first + nc && i < first + nc + nn;
            bool band = i >= first + nc + nn;
            if (near || band) {
                REQUIRE(s.x >= 0.0f);
                REQUIRE(s.x <= 1.0f);
                REQUIRE(s.y >= 0.0f);
                REQUIRE(s.y <= 1.0f);
                CHECK(s.pad == 0.0f);
            }
            double d = signed_distance(shape, p);
            double e = std::fabs(double(s.sdf) - normalized_sdf(d, kSpread));
            // A NaN becomes the worst and stays: the check below then fails.
            if (!std::isnan(worst_error) && (std::isnan(e) || e > worst_error))
                worst_error = e, worst = i;
            if (near) {
                // Near points are kept only inside the band: |d| < r + 1.
                CHECK(std::fabs(d) < kSpread + 1 + 1e-3);
                if (std::fabs(d) <= f.settings.near_offset + 1e-3) ++close_to_outline;
            }
            if (band) CHECK(in_band_texel(grid, p.x, p.y, 1e-4));
        }
        INFO("worst error " << worst_error << " at sample " << worst);
        CHECK(worst_error <= 1e-4);
        // Half of the near points are drawn within near_offset of the outline.
        CHECK(double(close_to_outline) > 0.4 * nn);
    }
}

TEST_CASE("training samples follow their seeds", "[model][samples]") {
    Fixture f;
    TrainingSamples a = f.build({11, 22}), b = f.build({11, 22}), c = f.build({11, 23});
    CHECK(a.info == b.info);
    CHECK(a.samples == b.samples);
    // Glyph 0 keeps its seed: identical; glyph 1's random sections change.
    std::size_t end0 = 4 * std::size_t(a.info[0] + a.info[1] + a.info[2] + a.info[3]);
    REQUIRE(c.samples.size() >= end0);
    CHECK(std::vector<float>(a.samples.begin(), a.samples.begin() + long(end0)) ==
          std::vector<float>(c.samples.begin(), c.samples.begin() + long(end0)));
    CHECK(c.info[5] == a.info[5]); // the centres do not depend on the seed
    std::size_t random1 = 4 * std::size_t(a.info[4] + a.info[5]);
    REQUIRE(a.samples.size() > random1);
    REQUIRE(c.samples.size() > random1);
    std::size_t n = std::min(a.samples.size(), c.samples.size()) - random1, differ = 0;
    for (std::size_t i = 0; i < n; ++i)
        differ += a.samples[random1 + i] != c.samples[random1 + i];
    CHECK(differ > n / 2);
}

TEST_CASE("training samples reject inconsistent glyph counts", "[model][samples]") {
    Fixture f;
    // Too few seeds, too few grids, too few shapes for the device shapes.
    CHECK(test::error_kind_of([&] { f.build({11}); }) == ErrorKind::InvalidArgument);
    std::vector<SdfGrid> one_grid(f.grids.begin(), f.grids.begin() + 1);
    CHECK(test::error_kind_of([&] {
              build_training_samples(f.sampler, f.device, f.shapes, one_grid, kSpread, {1, 2});
          }) == ErrorKind::InvalidArgument);
    std::vector<const PreparedShape*> one_shape(f.shapes.begin(), f.shapes.begin() + 1);
    CHECK(test::error_kind_of([&] {
              build_training_samples(f.sampler, f.device, one_shape, one_grid, kSpread, {1});
          }) == ErrorKind::InvalidArgument);
    SampleSettings negative;
    negative.near = -1;
    CHECK(test::error_kind_of([&] {
              build_training_samples(f.sampler, f.device, f.shapes, f.grids, kSpread, {1, 2},
                                     negative);
          }) == ErrorKind::InvalidArgument);
}

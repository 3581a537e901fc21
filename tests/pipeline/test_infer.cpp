// noc::infer against the C++ twin of inference, at the trained size and re-inferred finer.
#include "support/assertions.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include "noc/inference/mask_refinement.hpp"
#include "noc/inference/reference_texture.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/pipeline/infer.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

// A pack of real glyph masks with random models (inference does not care how they were made).
NocPack random_pack(const std::vector<PreparedGlyph>& glyphs) {
    NocPack p;
    p.font_name = "Random";
    p.units_per_em = 1000;
    const std::uint32_t N = static_cast<std::uint32_t>(glyphs.size());
    CacheBufferLayout layout(p.config, N);
    p.params.assign(layout.total_floats(), 0.0f);
    std::vector<SdfGrid> grids = test::exact_grids(test::runtime(), glyphs, 64);
    for (std::uint32_t g = 0; g < N; ++g) {
        layout.scatter_model(g, test::random_model(p.config, 300 + g), p.params);
        p.masks.insert(p.masks.end(), grids[g].mask.begin(), grids[g].mask.end());
        PackGlyph pg;
        pg.codepoint = glyphs[g].outline.codepoint;
        pg.fit_scale = glyphs[g].fit.scale;
        p.glyphs.push_back(pg);
    }
    return p;
}

} // namespace

TEST_CASE("infer at the trained size equals the C++ twin", "[pipeline][infer]") {
    std::vector<PreparedGlyph> glyphs =
        test::prepared_glyphs("EBGaramond-Regular.ttf", {U'g', U'W'});
    NocPack p = random_pack(glyphs);
    InferredTextures t = infer(test::runtime(), p);
    REQUIRE(t.size == 64);
    REQUIRE(t.count == 2);
    REQUIRE(t.texels.size() == 2u * 64 * 64);
    CacheBufferLayout layout(p.config, 2);
    const std::size_t n = 64 * 64;
    for (std::uint32_t g = 0; g < 2; ++g) {
        std::vector<std::uint8_t> mask(p.masks.begin() + g * n, p.masks.begin() + (g + 1) * n);
        std::vector<float> want =
            reference_texture(p.config, layout.gather_model(g, p.params), mask, 64);
        double worst = 0;
        for (std::size_t i = 0; i < n; ++i) {
            worst = test::worst_of(worst, double(std::fabs(t.texture(g)[i] - want[i])));
            if (mask[i] != mask_byte(MaskState::Band)) REQUIRE(t.texture(g)[i] == want[i]);
        }
        CHECK(worst <= 1e-5);
    }
}

TEST_CASE("infer at another size re-infers with refined masks", "[pipeline][infer]") {
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'S'});
    NocPack p = random_pack(glyphs);
    InferredTextures coarse = infer(test::runtime(), p);
    // A power of two and sizes that are not (finer and coarser than the trained 64).
    for (int size : {128, 100, 40}) {
        InferredTextures fine = infer(test::runtime(), p, size);
        REQUIRE(fine.size == size);
        // The masks noc::infer must have used, from the coarse texture (1.5 texels of band).
        std::vector<std::uint8_t> masks =
            refine_masks(coarse.texels, p.masks, 64, size, 1.5 / (2 * p.spread));
        std::vector<float> want = reference_texture(
            p.config, CacheBufferLayout(p.config, 1).gather_model(0, p.params), masks, size);
        double worst = 0;
        int band = 0;
        for (std::size_t i = 0; i < want.size(); ++i) {
            worst = test::worst_of(worst, double(std::fabs(fine.texels[i] - want[i])));
            band += masks[i] == mask_byte(MaskState::Band);
        }
        INFO("size " << size);
        CHECK(band > 4 * size);
        CHECK(worst <= 1e-5);
    }
}

TEST_CASE("infer refuses sizes out of bounds before any work", "[pipeline][infer]") {
    NocPack p;
    p.glyphs.resize(200);
    CHECK_NOTHROW(check_infer_size(p, 0));
    CHECK_NOTHROW(check_infer_size(p, 8));
    CHECK_NOTHROW(check_infer_size(p, 100));
    for (int bad : {-1, 1, 7, kMaxInferSize + 1})
        CHECK_THROWS_AS(check_infer_size(p, bad), Error);
    // 200 glyphs at 2048² floats are 3.2 GiB of textures: over the bound.
    CHECK_THROWS_AS(check_infer_size(p, 2048), Error);
    p.glyphs.resize(100);
    CHECK_NOTHROW(check_infer_size(p, 2048));
}

TEST_CASE("re-inference at 512 agrees with the twin on the refined band", "[pipeline][infer]") {
    // What `noc eval --infer-size 512` reads: compared on the band texels only (the twin runs the
    // double-precision network per texel; interior and exterior are exact values anyway).
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("DancingScript-Regular.ttf", {U'k'});
    NocPack p = random_pack(glyphs);
    InferredTextures coarse = infer(test::runtime(), p);
    InferredTextures fine = infer(test::runtime(), p, 512);
    std::vector<std::uint8_t> masks =
        refine_masks(coarse.texels, p.masks, 64, 512, 1.5 / (2 * p.spread));
    std::vector<float> model = CacheBufferLayout(p.config, 1).gather_model(0, p.params);
    double worst = 0;
    int band = 0;
    for (int r = 0; r < 512; r += 3)
        for (int c = 0; c < 512; ++c) {
            std::size_t i = std::size_t(r) * 512 + c;
            if (masks[i] != mask_byte(MaskState::Band)) {
                REQUIRE(fine.texels[i] ==
                        (masks[i] == mask_byte(MaskState::Interior) ? 1.0f : 0.0f));
                continue;
            }
            Vec2 t = texel_centre(c, r, 512);
            double want =
                std::clamp(ref_predict(p.config, model, {t.x / 512, t.y / 512}), 0.0, 1.0);
            worst = test::worst_of(worst, std::fabs(fine.texels[i] - want));
            ++band;
        }
    CHECK(band > 2000);
    CHECK(worst <= 1e-5);
}

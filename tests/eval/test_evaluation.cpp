// The evaluation's steps on a small case: glyphs matched to their models (and mismatches
// refused), the cache reference scoring the exact SDF as perfect, means, the table and the
// figure.
#include "support/test_helpers.hpp"

#include "noc/eval/evaluation.hpp"
#include "noc/eval/metrics.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/render/render_reference.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

// A font whose "pack" holds the glyph table only (no models yet).
EvalFont table_font(const std::string& file, const std::vector<char32_t>& chars) {
    EvalFont f;
    f.glyphs = test::prepared_glyphs(file, chars);
    f.stem = FontFace(test::font_path(file)).stem();
    for (const PreparedGlyph& g : f.glyphs) {
        PackGlyph pg;
        pg.codepoint = g.outline.codepoint;
        pg.fit_scale = g.fit.scale;
        f.pack.glyphs.push_back(pg);
    }
    return f;
}

} // namespace

TEST_CASE("glyphs are matched to their models by codepoint", "[eval]") {
    std::vector<EvalFont> fonts = {table_font("Arimo-Regular.ttf", {U'N', U'e'}),
                                   table_font("Creepster-Regular.ttf", {U'u'})};
    // The pack lists its glyphs in another order.
    std::swap(fonts[0].pack.glyphs[0], fonts[0].pack.glyphs[1]);
    std::vector<EvalGlyph> m = match_glyphs(fonts);
    REQUIRE(m.size() == 3);
    CHECK((m[0].font == 0 && m[0].glyph == 0 && m[0].model == 1));
    CHECK((m[1].font == 0 && m[1].glyph == 1 && m[1].model == 0));
    CHECK((m[2].font == 1 && m[2].glyph == 0 && m[2].model == 0));

    std::vector<EvalFont> missing = fonts;
    missing[1].pack.glyphs.clear();
    CHECK_THROWS_WITH(match_glyphs(missing), Catch::Contains("has no U+0075"));
    std::vector<EvalFont> refit = fonts;
    refit[0].pack.glyphs[0].fit_scale *= 1.01;
    CHECK_THROWS_WITH(match_glyphs(refit), Catch::Contains("another outline"));
    std::vector<EvalFont> config = fonts;
    config[1].pack.config.hidden = 32;
    CHECK_THROWS_WITH(match_glyphs(config), Catch::Contains("different model configurations"));
}

TEST_CASE("means per font and overall, the table and the figure", "[eval]") {
    std::vector<EvalFont> fonts = {table_font("Arimo-Regular.ttf", {U'N'}),
                                   table_font("Creepster-Regular.ttf", {U'e'})};
    std::vector<GlyphScore> scores(3);
    scores[0].font = fonts[0].stem, scores[0].cache = {40, 0.9, 0.01};
    scores[1].font = fonts[0].stem, scores[1].cache = {60, 1.0, 0.03};
    scores[2].font = fonts[1].stem, scores[2].cache = {50, 0.8, 0.02};
    EvalSummary s = summarize(fonts, scores);
    REQUIRE(s.fonts == std::vector<std::string>{fonts[0].stem, fonts[1].stem});
    CHECK(s.per_font.at(fonts[0].stem).cache.psnr == Approx(50));
    CHECK(s.per_font.at(fonts[0].stem).cache.rmse == Approx(0.02));
    CHECK(s.overall.cache.psnr == Approx(50));
    CHECK(s.overall.cache.ssim == Approx(0.9));
    std::string table = table1_markdown(s);
    CHECK_THAT(table, Catch::Contains("| Arimo-Regular | 50.00 | 0.9500 | 20.0000 |"));
    CHECK_THAT(table, Catch::Contains("| Overall | 50.00 | 0.9000 | 20.0000 |"));

    EvalReport r;
    r.summary = s;
    EvalSettings settings;
    CHECK_FALSE(write_figure("/nonexistent/dir/figure.png", U"xyz", r, settings));
}

TEST_CASE("the exact SDF scores perfectly against the cache reference", "[eval]") {
    // A "model" that reproduces the exact SDF: evaluating with the exact grid as candidate
    // must give the identical render (100 dB), and the vector reference a finite PSNR.
    EvalFont f = table_font("EBGaramond-Regular.ttf", {U'g'});
    EvalSettings settings;
    settings.render_size = 128;
    std::vector<EvalGlyph> m = match_glyphs({f});
    std::vector<SdfGrid> exact = test::exact_grids(test::runtime(), f.glyphs, 64);
    EvalRenders renders;
    RenderSettings rs;
    rs.pixels_per_texel = 2;
    renders.candidate.push_back(render_alpha_reference(exact[0].sdf, 64, 128, 128, rs));
    renders.cache_reference = renders.candidate;
    std::vector<GlyphScore> s = score_glyphs({f}, m, renders, settings);
    REQUIRE(s.size() == 1);
    CHECK(s[0].cache.psnr == 100.0);
    CHECK(s[0].cache.ssim == Approx(1.0));
    CHECK(s[0].vector.psnr > 20);
    CHECK(s[0].vector.psnr < 60);
    CHECK(s[0].reference_gap.psnr == Approx(s[0].vector.psnr));
    CHECK(s[0].codepoint == U'g');
}

TEST_CASE("a pack fitted to another grid than the glyphs is refused", "[eval][errors]") {
    std::vector<EvalFont> fonts = {table_font("Arimo-Regular.ttf", {U'N'})};
    fonts[0].pack.texture_size = 32; // the glyphs are fitted to 64
    CHECK_THROWS_WITH(match_glyphs(fonts), Catch::Contains("32x32 textures"));
    fonts[0].pack.texture_size = 64;
    fonts[0].pack.margin = 2;
    CHECK_THROWS_WITH(match_glyphs(fonts), Catch::Contains("margin"));
}

TEST_CASE("a pack of another spread is rendered and referenced with its own",
          "[eval][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    // The same glyph baked at the default spread and at 8: a model of r = 8 outputs d / 16 + 0.5,
    // so rendered as if r were 4 its edge ramp would be half as steep (and its reference SDF
    // normalised for another r). Both must reach the same fidelity against the outline.
    EvalSettings settings;
    settings.render_size = 256;
    double vector_psnr[2] = {0, 0}, cache_psnr[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        EvalFont f = table_font("Arimo-Regular.ttf", {U'N'});
        BakeOptions o;
        o.training.iterations = 400;
        o.training.batch = 4096;
        o.measure_accuracy = false;
        o.spread = k == 0 ? kDefaultSpread : 8.0;
        FontFace font(test::font_path("Arimo-Regular.ttf"));
        f.pack = bake(test::runtime(), font, std::vector<char32_t>{U'N'}, o).pack;
        REQUIRE(f.pack.spread == o.spread);
        std::vector<EvalGlyph> m = match_glyphs({f});
        EvalRenders renders = render_glyphs(test::runtime(), {f}, m, settings);
        std::vector<GlyphScore> s = score_glyphs({f}, m, renders, settings);
        REQUIRE(s.size() == 1);
        vector_psnr[k] = s[0].vector.psnr;
        cache_psnr[k] = s[0].cache.psnr;
    }
    INFO("vector PSNR r=4 " << vector_psnr[0] << " dB, r=8 " << vector_psnr[1] << " dB; cache "
                            << cache_psnr[0] << " and " << cache_psnr[1] << " dB");
    CHECK(vector_psnr[0] > 25);
    CHECK(std::fabs(vector_psnr[1] - vector_psnr[0]) < 3);
    CHECK(cache_psnr[1] > 30);
    // Packs of different spreads cannot share one evaluation.
    std::vector<EvalFont> two = {table_font("Arimo-Regular.ttf", {U'N'}),
                                 table_font("Arimo-Regular.ttf", {U'N'})};
    two[1].pack.spread = 8;
    CHECK_THROWS_WITH(match_glyphs(two), Catch::Contains("different spreads (4 and 8"));
}

TEST_CASE("the cache reference keeps its edge ramp when inferred on a finer grid", "[eval]") {
    // The exact SDF sampled on a 128 grid for a 64-texel glyph: its spread in that grid's texels
    // is twice the pack's, so the render at 256 pixels matches the one from the 64 grid but for
    // the finer sampling. Measured on PoCL: 55.1 dB; with the spread left at the pack's r in the
    // finer grid's texels (a ramp twice as steep) 34.3 dB.
    EvalFont f = table_font("Arimo-Regular.ttf", {U'o'});
    std::vector<EvalGlyph> m = match_glyphs({f});
    EvalSettings settings;
    settings.render_size = 256;
    settings.infer_size = 64;
    const auto coarse = render_cache_references(test::runtime(), {f}, m, settings);
    settings.infer_size = 128;
    const auto fine = render_cache_references(test::runtime(), {f}, m, settings);
    REQUIRE(coarse.size() == 1);
    REQUIRE(fine.size() == 1);
    const double p = psnr(fine[0], coarse[0]);
    INFO("the 128-grid reference against the 64-grid one: " << p << " dB");
    CHECK(p > 45.0);
}

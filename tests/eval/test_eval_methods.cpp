// The evaluation with the baselines: method lists, the table's column groups, a baseline-only
// run without packs, and the NOC's results unchanged by the baselines beside it.
#include "support/test_helpers.hpp"

#include "noc/eval/evaluation.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

using namespace noc;

TEST_CASE("method lists: names, order and bad entries", "[eval][baseline]") {
    CHECK(parse_eval_methods("noc") == std::vector<EvalMethod>{EvalMethod::Noc});
    CHECK(parse_eval_methods("gauss,noc,nerf") ==
          std::vector<EvalMethod>{EvalMethod::Gauss, EvalMethod::Noc, EvalMethod::Nerf});
    CHECK_THROWS_WITH(parse_eval_methods("noc,nerff"), Catch::Contains("unknown method 'nerff'") &&
                                                           Catch::Contains("noc, nerf, gauss"));
    CHECK_THROWS_WITH(parse_eval_methods("nerf,nerf"), Catch::Contains("named twice"));
    CHECK_THROWS_WITH(parse_eval_methods(""), Catch::Contains("unknown method ''"));
    CHECK_THROWS_WITH(parse_eval_methods("noc,"), Catch::Contains("unknown method ''"));
}

TEST_CASE("Table 1 with a column group per method", "[eval][baseline]") {
    EvalReport r;
    r.summary.fonts = {"Arimo-Regular"};
    r.summary.per_font["Arimo-Regular"] = {{50, 0.99, 0.01}, {45, 0.98, 0.02}};
    r.summary.overall = r.summary.per_font["Arimo-Regular"];
    MethodReport b;
    b.result.method = EvalMethod::Nerf;
    b.summary.fonts = r.summary.fonts;
    b.summary.per_font["Arimo-Regular"] = {{30, 0.9, 0.1}, {25, 0.8, 0.2}};
    b.summary.overall = b.summary.per_font["Arimo-Regular"];
    r.baselines.push_back(b);
    std::string v = table1_methods_markdown(r, true), c = table1_methods_markdown(r, false);
    CHECK_THAT(v, Catch::Contains("| font | NOC PSNR (vector) | SSIM | PxRMSE x1e3 | NeRF-MLP PSNR "
                                  "(vector) | SSIM | PxRMSE x1e3 |"));
    CHECK_THAT(v, Catch::Contains("| Arimo-Regular | 45.00 | 0.9800 | 20.0000 | 25.00 | 0.8000 | "
                                  "200.0000 |"));
    CHECK_THAT(v, Catch::Contains("| exact SDF PSNR (vector) |"));
    CHECK_THAT(c, !Catch::Contains("exact SDF"));
    CHECK_THAT(c, Catch::Contains("| Overall | 50.00 | 0.9900 | 10.0000 | 30.00 | 0.9000 | "
                                  "100.0000 |"));
    r.noc = false;
    CHECK_THAT(table1_methods_markdown(r, true),
               Catch::StartsWith("| font | NeRF-MLP PSNR (vector) |"));
}

TEST_CASE("a baseline evaluates without packs, and leaves the NOC's scores as they were",
          "[eval][baseline][nerf][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    EvalFont f;
    f.stem = "Arimo-Regular";
    f.glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'N', U'o'});
    EvalSettings settings;
    settings.render_size = 128;
    settings.infer_size = 64;
    BaselineOptions options;
    options.nerf_training.iterations = 40;
    options.nerf_training.batch = 512;
    CHECK_THROWS_WITH(evaluate(rt, {f}, settings, {}, options), Catch::Contains("no method"));
    EvalReport only = evaluate(rt, {f}, settings, {EvalMethod::Nerf}, options);
    CHECK_FALSE(only.noc);
    REQUIRE(only.baselines.size() == 1);
    REQUIRE(only.baselines[0].scores.size() == 2);
    CHECK(only.baselines[0].result.params_per_glyph == NerfConfig{}.total_params());
    CHECK(only.baselines[0].scores[1].codepoint == U'o');
    CHECK(only.baselines[0].summary.overall.vector.psnr > 5);
    std::string json = metrics_json("test", settings, {f}, only);
    CHECK_THAT(json, Catch::Contains("\"methods\"") && Catch::Contains("\"nerf\""));
    CHECK_THAT(json, !Catch::Contains("\"noc\""));

    // With a pack: the NOC's scores are those of an evaluation of the NOC alone.
    f.pack = test::quick_bake("Arimo-Regular.ttf", {U'N', U'o'}, 3);
    EvalReport noc = evaluate(rt, {f}, settings);
    EvalReport both = evaluate(rt, {f}, settings, {EvalMethod::Noc, EvalMethod::Nerf}, options);
    REQUIRE(both.scores.size() == noc.scores.size());
    for (std::size_t i = 0; i < noc.scores.size(); ++i) {
        CHECK(both.scores[i].cache.psnr == noc.scores[i].cache.psnr);
        CHECK(both.scores[i].vector.ssim == noc.scores[i].vector.ssim);
    }
    // The same NeRF-MLP as without the NOC: trained on the same glyphs with the same seed.
    CHECK(both.baselines[0].scores[0].vector.psnr == only.baselines[0].scores[0].vector.psnr);
}

// noc refine's library call: the image phase on a baked pack brings the glyph's render at the
// display size closer to the outline's exact coverage, changes only parameters (masks, glyph
// table and font stay), repeats bit for bit, and refuses another font before any work.
#include "support/test_helpers.hpp"

#include "noc/eval/metrics.hpp"
#include "noc/feedback/edit_frame.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

using namespace noc;

TEST_CASE("refine_pack sharpens a glyph at the display size and keeps the rest",
          "[pipeline][image][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    const NocPack pack = test::quick_bake("EBGaramond-Regular.ttf", {U'g'}, 3);
    FontFace font(test::font_path("EBGaramond-Regular.ttf"));
    RefineOptions options;
    options.image.iterations = 150;
    options.image.random_sizes = 0;
    const NocPack refined = refine_pack(rt, pack, font, options);

    CHECK(refined.masks == pack.masks);
    CHECK(refined.glyphs.size() == pack.glyphs.size());
    CHECK(refined.glyphs[0].fit_scale == pack.glyphs[0].fit_scale);
    CHECK(refined.params != pack.params);
    bool noted = false;
    for (const auto& n : refined.notes)
        noted = noted || n.first == "image_phase";
    CHECK(noted);

    // The render at 512 (as noc eval --infer-size 512 draws it) against the vector reference.
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("EBGaramond-Regular.ttf", {U'g'});
    const std::vector<float> reference = coverage_reference(glyphs[0].shape, 64, 512, 512);
    const double before = psnr(render_pack_glyph(rt, pack, 0, 512, 512), reference);
    const double after = psnr(render_pack_glyph(rt, refined, 0, 512, 512), reference);
    INFO("before " << before << " dB, after " << after << " dB");
    CHECK(after > before + 1.0);

    // Repeatable bit for bit.
    CHECK(refine_pack(rt, pack, font, options).params == refined.params);
}

TEST_CASE("refine_pack refuses another font and empty settings before any work",
          "[pipeline][image]") {
    Runtime& rt = test::runtime();
    const NocPack pack = test::quick_bake("Arimo-Regular.ttf", {U'o'}, 5);
    RefineOptions options;
    options.image.iterations = 10;
    FontFace other(test::font_path("CarterOne-Regular.ttf"));
    CHECK_THROWS_WITH(refine_pack(rt, pack, other, options),
                      Catch::Contains("not the font the pack was baked from"));
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    options.image.iterations = 0;
    CHECK_THROWS_AS(refine_pack(rt, pack, font, options), Error);
    options.image.iterations = 10;
    options.image.frac_pixels = 1.5;
    CHECK_THROWS_WITH(refine_pack(rt, pack, font, options), Catch::Contains("pixel fraction"));
}

TEST_CASE("refine_pack keeps one note of each kind and refuses a full pack before training",
          "[pipeline][image]") {
    Runtime& rt = test::runtime();
    const NocPack pack = test::quick_bake("Arimo-Regular.ttf", {U'o'}, 5);
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    RefineOptions options;
    options.image.iterations = 2;
    options.image.random_sizes = 0;
    // Refined twice: the second replaces the first's notes instead of adding to them.
    const NocPack once = refine_pack(rt, pack, font, options);
    const NocPack twice = refine_pack(rt, once, font, options);
    CHECK(twice.notes.size() == once.notes.size());
    auto count = [](const NocPack& p, const std::string& key) {
        int n = 0;
        for (const auto& kv : p.notes)
            n += kv.first == key;
        return n;
    };
    CHECK(count(twice, "refine_seconds") == 1);
    CHECK(count(twice, "image_phase") == 1);

    // A pack with no room for the refine's notes is refused before any training.
    NocPack full = pack;
    while (full.notes.size() < kMaxPackNotes)
        full.notes.push_back({"n" + std::to_string(full.notes.size()), "x"});
    CHECK_THROWS_WITH(refine_pack(rt, full, font, options),
                      Catch::Contains("more than a pack holds"));
}

// A small quality regression: a few of the data set's hardest glyphs baked with reduced
// settings must keep their Table 1 score (cache reference) above a floor measured on PoCL with
// a margin. A change that quietly costs quality — in sampling, training, inference or the
// render path — fails here, not only in the full Table 1 run.
#include "support/test_helpers.hpp"

#include "noc/eval/evaluation.hpp"
#include "noc/pipeline/bake.hpp"

#include <catch2/catch.hpp>

using namespace noc;

TEST_CASE("reduced bakes keep their Table 1 quality", "[eval][quality][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    BakeOptions opt;
    opt.training.iterations = 400;
    opt.training.batch = 4096;
    opt.training.decay_every = 150; // the paper's schedule, compressed
    opt.measure_accuracy = false;
    std::vector<EvalFont> fonts;
    for (const auto& [file, chars] : std::vector<std::pair<std::string, std::vector<char32_t>>>{
             {"DancingScript-Regular.ttf", {U'k', U'Z'}}, {"EBGaramond-Regular.ttf", {U'W'}}}) {
        FontFace font(test::font_path(file));
        EvalFont f;
        f.stem = font.stem();
        f.glyphs = prepare_glyphs(font, chars);
        f.pack = bake(rt, font, f.glyphs, opt).pack;
        fonts.push_back(std::move(f));
    }
    EvalSettings settings;
    settings.backend = default_pool_backend(rt.info());
    EvalReport r = evaluate(rt, fonts, settings);
    const ScoreMeans& all = r.summary.overall;
    INFO("cache PSNR " << all.cache.psnr << " dB, SSIM " << all.cache.ssim << "; vector PSNR "
                       << all.vector.psnr);
    // Measured on PoCL (seeded, repeatable): cache 40.04 dB, SSIM 0.9988; vector 31.26 dB. The
    // floors sit 2 dB (cache) and 1.5 dB (vector) below.
    CHECK(all.cache.psnr > 38.0);
    CHECK(all.cache.ssim > 0.997);
    CHECK(all.vector.psnr > 29.75);
    for (const GlyphScore& g : r.scores) {
        INFO(g.font << " U+" << std::hex << static_cast<unsigned>(g.codepoint) << std::dec << ": "
                    << g.cache.psnr << " dB");
        CHECK(g.cache.psnr > 37.5); // measured 39.8-40.4 dB per glyph
    }
    // Re-inference at 512 (coarse to fine) against the exact coverage, as README reports it.
    settings.infer_size = 512;
    EvalReport fine = evaluate(rt, fonts, settings);
    INFO("512: vector PSNR " << fine.summary.overall.vector.psnr);
    // Measured on PoCL: 31.07 dB (these short bakes learn little between the texel centres).
    CHECK(fine.summary.overall.vector.psnr > 29.5);
}

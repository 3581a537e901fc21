#include "support/test_helpers.hpp"

#include "noc/eval/model_accuracy.hpp"
#include "noc/font/prepared_glyph.hpp"
#include "noc/model/trainer.hpp"
#include "noc/runtime/errors.hpp"
#include "support/workloads.hpp"

#include <catch2/catch.hpp>

using namespace noc;

namespace {

struct Glyphs {
    std::vector<PreparedGlyph> glyphs;
    std::vector<const PreparedShape*> shapes;
    std::vector<std::uint32_t> keys;
    Glyphs(const std::string& font_file, const std::u32string& chars) {
        FontFace font(test::font_path(font_file));
        for (char32_t c : chars)
            glyphs.push_back(prepare_glyph(font, c));
        for (const PreparedGlyph& g : glyphs) {
            shapes.push_back(&g.shape);
            keys.push_back(g.outline.codepoint);
        }
    }
};

TrainSettings small_settings(int iterations, int batch) {
    TrainSettings s;
    s.iterations = iterations;
    s.batch = batch;
    s.samples.near = 4096;
    s.samples.band = 2048;
    s.report_every = 10;
    s.report_seconds = 0; // a report every 10 steps only: 30 of them below
    return s;
}

} // namespace

// Not in the portable subset: 300 steps take 2.5 minutes on rusticl (it passes there).
TEST_CASE("a small training run learns the glyph", "[train]") {
    Glyphs g("Arimo-Regular.ttf", U"o");
    TrainSettings s = small_settings(300, 2048);
    std::vector<double> losses;
    Trainer trainer(test::runtime(), ModelConfig{}, s);
    TrainResult r = trainer.train(g.shapes, g.keys, 64, 4.0,
                                  [&](const TrainProgress& p) { losses.push_back(p.loss); });
    REQUIRE(losses.size() == 30);
    // The loss (smooth L1 = MSE/2 here) falls 2,700x in 300 steps on PoCL (0.0101 -> 3.7e-6);
    // asked for: 1,000x.
    CHECK(losses.back() < 1e-3 * losses.front());
    std::vector<ModelAccuracy> rep =
        measure_model_accuracy(test::runtime(), r.layout, r.params, g.shapes, r.exact, 4.0, 2000);
    // The same model untrained (0 iterations) is the yardstick.
    TrainSettings none = s;
    none.iterations = 0;
    TrainResult r0 = Trainer(test::runtime(), ModelConfig{}, none).train(g.shapes, g.keys);
    std::vector<ModelAccuracy> rep0 = measure_model_accuracy(test::runtime(), r0.layout, r0.params,
                                                             g.shapes, r0.exact, 4.0, 2000);
    INFO("losses " << losses.front() << " -> " << losses.back());
    INFO("untrained centres rms " << rep0[0].centres.rms << "; trained centres rms "
                                  << rep[0].centres.rms << " max " << rep[0].centres.max
                                  << ", random rms " << rep[0].random.rms);
    // Measured on PoCL (seeded, repeatable): untrained 2.57 texels RMS over the band; this
    // 300-step run 0.0184 at the texel centres (140x less) and 0.0513 at random band points.
    // The bounds leave about 1.6x for other devices' rounding; a training that learns half as
    // well fails them.
    CHECK(rep[0].centres.rms < rep0[0].centres.rms / 80);
    CHECK(rep[0].centres.rms < 0.03);
    CHECK(rep[0].random.rms < 0.08);
    CHECK(rep[0].centres.count > 500);
}

TEST_CASE("training is repeatable and independent of the batch of glyphs", "[train][portable]") {
    Glyphs g("CarterOne-Regular.ttf", U"aQ7");
    TrainSettings s = small_settings(20, 256);
    Trainer trainer(test::runtime(), ModelConfig{}, s);
    TrainResult batched = trainer.train(g.shapes, g.keys);
    TrainResult again = trainer.train(g.shapes, g.keys);
    CHECK(batched.params == again.params);
    for (std::size_t i = 0; i < g.shapes.size(); ++i) {
        TrainResult single = trainer.train({g.shapes[i]}, {g.keys[i]});
        std::vector<float> a =
            batched.layout.gather_model(static_cast<std::uint32_t>(i), batched.params);
        std::vector<float> b = single.layout.gather_model(0, single.params);
        CHECK(a == b); // bit-identical
    }
    TrainSettings other = s;
    other.seed = 2;
    TrainResult different = Trainer(test::runtime(), ModelConfig{}, other).train(g.shapes, g.keys);
    CHECK(different.params != batched.params);
}

TEST_CASE("training settings are validated", "[train][errors]") {
    TrainSettings s;
    s.batch = 100; // not a multiple of 32
    CHECK_THROWS_AS(s.validate(), Error);
    s = TrainSettings{};
    s.frac_centres = 0.8;
    s.frac_near = 0.5;
    CHECK_THROWS_AS(s.validate(), Error);
    CHECK_THROWS_AS(Trainer(test::runtime(), ModelConfig{}, s), Error);
}

TEST_CASE("the training workload's FLOP count", "[train][workload]") {
    // 8->64->64->1: 4,672 multiply-adds; forward, weight gradient and input gradient take 2 FLOP
    // each per multiply-add (28,032), and the encoding's gather and scatter 2 x 4 levels x
    // 2 features x 4 vertices x 2 (128): bench_train's 28,160 FLOP per sample.
    CHECK(workload::train_flop_per_sample(ModelConfig{}) == 28160);
    ModelConfig deep;
    deep.hidden = 32;
    deep.hidden_layers = 3;
    CHECK(workload::train_flop_per_sample(deep) == 6.0 * (8 * 32 + 2 * 32 * 32 + 32) + 128);
}

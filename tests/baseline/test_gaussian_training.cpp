// The Gaussian-splatting baseline's trainer: the loss falls and the fit approaches the
// coverage, repeats agree bit for bit, and a glyph's result does not depend on its batch.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/baseline/gaussian_trainer.hpp"
#include "noc/eval/metrics.hpp"
#include "noc/geometry/coverage_reference.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <iostream>
#include <map>

using namespace noc;

namespace {

// A small run that still fits: 300 splats, 64² pixels, 300 steps.
GaussianConfig small_config() {
    GaussianConfig c;
    c.count = 300;
    c.min_scale = 0.3;
    return c;
}

GaussianSettings small_settings(int iterations) {
    GaussianSettings s;
    s.iterations = iterations;
    s.train_size = 64;
    s.report_every = 1000;
    return s;
}

std::vector<float> glyph_params(const GaussianModels& m, std::uint32_t g) {
    const std::size_t pp = m.config.total_params();
    return {m.params.begin() + g * pp, m.params.begin() + (g + 1) * pp};
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

} // namespace

TEST_CASE("gaussian training fits a glyph's coverage", "[baseline][gaussian]") {
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'A'});
    const std::vector<std::uint32_t> keys = {U'A'};
    Runtime& rt = test::runtime();
    GaussianModels start =
        GaussianTrainer(rt, small_config(), small_settings(1)).train(test::shapes_of(glyphs), keys);
    int reports = 0;
    GaussianSettings s = small_settings(300);
    s.report_every = 100;
    GaussianModels m =
        GaussianTrainer(rt, small_config(), s)
            .train(test::shapes_of(glyphs), keys, 64, [&](const GaussianProgress& p) {
                ++reports;
                CHECK(p.iterations == 300);
                CHECK(p.loss > 0);
            });
    CHECK(reports == 3);
    REQUIRE(m.glyphs == 1);
    REQUIRE(m.params.size() == small_config().total_params());
    INFO("loss " << start.last_loss[0] << " -> " << m.last_loss[0]);
    CHECK(m.last_loss[0] < 0.25 * start.last_loss[0]);

    // The fitted render against the exact coverage, at the training size and magnified.
    for (int side : {64, 256}) {
        std::vector<float> img = render_gaussians(rt, m, side, side)[0];
        std::vector<float> ref = coverage_reference(glyphs[0].shape, 64, side, side);
        double p = psnr(img, ref);
        INFO(side << "x" << side << ": " << p << " dB");
        CHECK(p > (side == 64 ? 27.0 : 20.5)); // measured on PoCL: 28.9 and 22.1 dB
    }
}

TEST_CASE("gaussian training repeats and does not depend on the batch", "[baseline][gaussian]") {
    std::vector<PreparedGlyph> glyphs =
        test::prepared_glyphs("Arimo-Regular.ttf", {U'o', U'A', U' ', U'g'});
    Runtime& rt = test::runtime();
    GaussianTrainer tr(rt, small_config(), small_settings(40));
    GaussianModels all = tr.train(test::shapes_of(glyphs), {U'o', U'A', U' ', U'g'});
    GaussianModels again = tr.train(test::shapes_of(glyphs), {U'o', U'A', U' ', U'g'});
    CHECK(same_bits(all.params, again.params));
    GaussianModels alone = tr.train({&glyphs[1].shape}, {U'A'});
    CHECK(same_bits(glyph_params(all, 1), alone.params));
    CHECK(alone.last_loss[0] == all.last_loss[1]);
    // The key seeds the initialisation: the same outline under another key starts elsewhere.
    GaussianModels other = tr.train({&glyphs[1].shape}, {U'B'});
    CHECK_FALSE(same_bits(other.params, alone.params));
    // The empty glyph (a space) fades its splats out.
    std::vector<float> blank = render_gaussians(rt, all, 64, 64)[2];
    double most = 0;
    for (float v : blank)
        most = test::worst_of(most, v); // a NaN fails the check below
    CHECK(most < 0.5);
    CHECK(tr.train({}, {}).glyphs == 0);
}

// Hidden: where a training step's time goes, per kernel, at the evaluation's defaults (2,569
// splats, 512² and 256² coverage) on two glyphs. Run with "[.gaussian-train-timing]".
TEST_CASE("gaussian training timing per kernel", "[.gaussian-train-timing]") {
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'A', U'g'});
    Runtime& rt = test::runtime();
    for (int size : {256, 512}) {
        GaussianSettings s;
        s.iterations = 40;
        s.train_size = size;
        s.report_every = 1000;
        const bool was = rt.recording_launch_times();
        rt.record_launch_times(true);
        const std::map<std::string, LaunchTime> before = rt.launch_times();
        GaussianModels m =
            GaussianTrainer(rt, GaussianConfig{}, s).train(test::shapes_of(glyphs), {U'A', U'g'});
        std::map<std::string, LaunchTime> after = rt.launch_times();
        rt.record_launch_times(was);
        double device = 0;
        for (auto& [name, t] : after) {
            auto it = before.find(name);
            if (it != before.end()) t.seconds -= it->second.seconds;
            device += t.seconds;
        }
        std::cout << size << "² coverage, 2 glyphs, " << s.iterations << " steps: " << m.seconds
                  << " s wall, " << device << " s in kernels; per step and glyph:\n";
        for (const auto& [name, t] : after)
            if (t.seconds > 0)
                std::cout << "  " << name << " " << t.seconds / s.iterations / 2 * 1e3 << " ms\n";
    }
}

TEST_CASE("the Gaussian learning rate falls from lr to lr * lr_final over the iterations",
          "[baseline][gaussian]") {
    GaussianSettings s;
    s.iterations = 5;
    s.lr = 0.02;
    s.lr_final = 0.05;
    CHECK(gaussian_learning_rate(s, 0) == Approx(0.02).epsilon(1e-12));
    CHECK(gaussian_learning_rate(s, 2) == Approx(0.02 * std::sqrt(0.05)).epsilon(1e-12));
    CHECK(gaussian_learning_rate(s, 4) == Approx(0.001).epsilon(1e-12));
}

// The trainer steps with the schedule's rate of each step: with a final factor of 1e-30 over two
// steps, the second moves nothing, so two steps train the models one step does.
TEST_CASE("gaussian training steps at the schedule's rate of each step", "[baseline][gaussian]") {
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'A'});
    Runtime& rt = test::runtime();
    GaussianSettings s = small_settings(1);
    s.lr_final = 1e-30;
    const GaussianModels one = GaussianTrainer(rt, small_config(), s).train(test::shapes_of(glyphs), {U'A'});
    s.iterations = 2;
    const GaussianModels two = GaussianTrainer(rt, small_config(), s).train(test::shapes_of(glyphs), {U'A'});
    s.lr_final = 1; // the same two steps at the full rate move on
    const GaussianModels full = GaussianTrainer(rt, small_config(), s).train(test::shapes_of(glyphs), {U'A'});
    const double late = test::max_abs_diff(one.params, two.params);
    const double moved = test::max_abs_diff(one.params, full.params);
    INFO("second step at lr * 1e-30 moved " << late << ", at lr " << moved);
    CHECK(late < 1e-6);
    CHECK(moved > 1e-4);
}

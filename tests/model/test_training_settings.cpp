// The paper's training defaults, the learning-rate schedule and the range checks.
#include "noc/model/model_config.hpp"
#include "noc/model/training_settings.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace noc;

TEST_CASE("training settings default to the paper's values", "[model][settings]") {
    TrainSettings t;
    CHECK(t.iterations == 3000);
    CHECK(t.batch == 16384);
    CHECK(t.lr == 1e-2);
    CHECK(t.lr_decay == 0.1);
    CHECK(t.decay_every == 1000);
    CHECK(t.huber_beta == 1.0);
    CHECK(t.seed == 1u);
    CHECK(t.frac_centres == 0.85);
    CHECK(t.frac_near == 0.10);
    CHECK(t.report_every > 0);

    const AdamSettings& a = t.adam;
    CHECK(a.beta1 == 0.9);
    CHECK(a.beta2 == 0.99);
    CHECK(a.eps == 1e-15);

    const SampleSettings& s = t.samples;
    CHECK(s.near == 32768);
    CHECK(s.band == 16384);
    CHECK(s.near_offset == 0.1);

    CHECK(kBatchQuantum == NOC_CHUNKS * NOC_TILE);
    CHECK(t.batch % kBatchQuantum == 0);
    CHECK_NOTHROW(t.validate());
}

TEST_CASE("the model configuration defaults to the paper's model", "[model][settings]") {
    ModelConfig c;
    CHECK(c.levels == 4);
    CHECK(c.features == 2);
    CHECK(c.base_resolution == 16);
    CHECK(c.per_level_scale == 1.5);
    CHECK(c.log2_table_size == 14);
    CHECK(c.hidden == 64);
    CHECK(c.hidden_layers == 2);
    // By hand: grids (17^2 + 25^2 + 37^2 + 55^2) * 2 = 10616, all dense under 2^14; MLP
    // 8*64+64 + 64*64+64 + 64+1 = 4801.
    CHECK(c.resolution(0) == 16);
    CHECK(c.resolution(1) == 24);
    CHECK(c.resolution(2) == 36);
    CHECK(c.resolution(3) == 54);
    CHECK(c.entries(3) == 55u * 55u);
    CHECK(c.total_params() == 15417u);
    CHECK_NOTHROW(c.validate());
}

TEST_CASE("the learning rate decays tenfold every 1000 steps", "[model][settings]") {
    TrainSettings t;
    const std::vector<std::pair<int, double>> expected = {{0, 1e-2},    {999, 1e-2},  {1000, 1e-3},
                                                          {1999, 1e-3}, {2000, 1e-4}, {2999, 1e-4}};
    for (const auto& [step, lr] : expected) {
        INFO("step " << step);
        CHECK(learning_rate(t, step) == Approx(lr).epsilon(1e-12));
    }
    t.lr = 0.5;
    t.lr_decay = 0.5;
    t.decay_every = 3;
    CHECK(learning_rate(t, 2) == Approx(0.5));
    CHECK(learning_rate(t, 3) == Approx(0.25));
    CHECK(learning_rate(t, 8) == Approx(0.125));
}

TEST_CASE("training settings reject each value out of range", "[model][settings]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<std::pair<const char*, std::function<void(TrainSettings&)>>> bad = {
        {"negative iterations", [](TrainSettings& t) { t.iterations = -1; }},
        {"batch 0", [](TrainSettings& t) { t.batch = 0; }},
        {"batch off the quantum", [](TrainSettings& t) { t.batch = 16384 + kBatchQuantum / 2; }},
        {"batch over 2^24", [](TrainSettings& t) { t.batch = (1 << 24) + kBatchQuantum; }},
        {"negative lr", [](TrainSettings& t) { t.lr = -1e-2; }},
        {"zero lr", [](TrainSettings& t) { t.lr = 0; }},
        {"NaN lr", [nan](TrainSettings& t) { t.lr = nan; }},
        {"infinite lr", [](TrainSettings& t) { t.lr = std::numeric_limits<double>::infinity(); }},
        {"zero decay", [](TrainSettings& t) { t.lr_decay = 0; }},
        {"decay_every 0", [](TrainSettings& t) { t.decay_every = 0; }},
        {"beta1 1", [](TrainSettings& t) { t.adam.beta1 = 1.0; }},
        {"negative beta1", [](TrainSettings& t) { t.adam.beta1 = -0.1; }},
        {"beta2 1", [](TrainSettings& t) { t.adam.beta2 = 1.0; }},
        {"eps 0", [](TrainSettings& t) { t.adam.eps = 0; }},
        {"huber beta 0", [](TrainSettings& t) { t.huber_beta = 0; }},
        {"fractions over 1", [](TrainSettings& t) { t.frac_centres = 0.95; }},
        {"negative fraction", [](TrainSettings& t) { t.frac_near = -0.05; }},
        {"NaN fraction", [nan](TrainSettings& t) { t.frac_centres = nan; }},
        {"negative near count", [](TrainSettings& t) { t.samples.near = -1; }},
        {"band count over 2^22", [](TrainSettings& t) { t.samples.band = (1 << 22) + 1; }},
        {"near_offset 0", [](TrainSettings& t) { t.samples.near_offset = 0; }},
        {"near_offset over 64", [](TrainSettings& t) { t.samples.near_offset = 64.5; }},
        {"report_every 0", [](TrainSettings& t) { t.report_every = 0; }},
    };
    for (const auto& [what, change] : bad) {
        INFO(what);
        TrainSettings t;
        change(t);
        try {
            t.validate();
            FAIL("accepted " << what);
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::InvalidArgument);
        }
    }
}

TEST_CASE("training settings accept the edges of their ranges", "[model][settings]") {
    TrainSettings t;
    t.batch = kBatchQuantum;
    t.frac_centres = 0.75;
    t.frac_near = 0.25; // sums to exactly 1
    t.samples.near_offset = 64;
    t.samples.near = 0;
    t.samples.band = 1 << 22;
    t.iterations = 0;
    t.adam.beta1 = 0;
    CHECK_NOTHROW(t.validate());
}

TEST_CASE("the image phase's learning rate falls smoothly to lr * lr_final at its last step",
          "[model][settings]") {
    ImagePhaseSettings im;
    im.iterations = 3;
    im.lr = 0.004;
    im.lr_final = 0.25;
    CHECK(image_learning_rate(im, 0) == Approx(0.004).epsilon(1e-12));
    CHECK(image_learning_rate(im, 1) == Approx(0.002).epsilon(1e-12)); // 0.004 * 0.25^(1/2)
    CHECK(image_learning_rate(im, 2) == Approx(0.001).epsilon(1e-12));
}

TEST_CASE("training settings that differ in any one value are not the same training",
          "[model][settings]") {
    const std::vector<std::pair<const char*, std::function<void(TrainSettings&)>>> changes = {
        {"iterations", [](TrainSettings& t) { t.iterations += 1; }},
        {"batch", [](TrainSettings& t) { t.batch *= 2; }},
        {"lr", [](TrainSettings& t) { t.lr *= 2; }},
        {"lr_decay", [](TrainSettings& t) { t.lr_decay = 0.5; }},
        {"decay_every", [](TrainSettings& t) { t.decay_every += 1; }},
        {"beta1", [](TrainSettings& t) { t.adam.beta1 = 0.8; }},
        {"beta2", [](TrainSettings& t) { t.adam.beta2 = 0.9; }},
        {"eps", [](TrainSettings& t) { t.adam.eps *= 2; }},
        {"huber_beta", [](TrainSettings& t) { t.huber_beta *= 2; }},
        {"seed", [](TrainSettings& t) { t.seed += 1; }},
        {"frac_centres", [](TrainSettings& t) { t.frac_centres = 0.3; }},
        {"frac_near", [](TrainSettings& t) { t.frac_near = 0.2; }},
        {"near samples", [](TrainSettings& t) { t.samples.near += 1; }},
        {"band samples", [](TrainSettings& t) { t.samples.band += 1; }},
        {"near offset", [](TrainSettings& t) { t.samples.near_offset *= 2; }},
        {"image iterations", [](TrainSettings& t) { t.image.iterations += 1; }},
        {"image target", [](TrainSettings& t) { t.image.target = ImageTarget::ExactSdf; }},
        {"image weight", [](TrainSettings& t) { t.image.weight *= 2; }},
        {"image lr", [](TrainSettings& t) { t.image.lr *= 2; }},
        {"image lr_final", [](TrainSettings& t) { t.image.lr_final *= 2; }},
        {"image pixel share", [](TrainSettings& t) { t.image.frac_pixels /= 2; }},
        {"image display size", [](TrainSettings& t) { t.image.display_size += 1; }},
        {"image random sizes", [](TrainSettings& t) { t.image.random_sizes += 1; }},
        {"image sub-scanlines", [](TrainSettings& t) { t.image.subrows += 1; }},
        {"image max pixels", [](TrainSettings& t) { t.image.max_pixels += 1; }},
        {"image edge texels", [](TrainSettings& t) { t.image.edge_texels += 1; }},
        {"image edge weight", [](TrainSettings& t) { t.image.edge_weight += 1; }},
    };
    const TrainSettings base;
    CHECK(same_training(base, base));
    for (const auto& [what, change] : changes) {
        INFO(what);
        TrainSettings t = base;
        change(t);
        CHECK_FALSE(same_training(base, t));
        CHECK_FALSE(same_training(t, base));
    }
}

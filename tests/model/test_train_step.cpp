// train_step against its C++ twin: the kernel's gradient blocks of a glyph, summed, equal the
// double-precision gradient of the same batch — the sample choice replayed on the host — and
// the loss it reports, with the image phase's pixels in the batch; a glyph without samples gets
// nothing.
#include "support/assertions.hpp"
#include "support/launch_choices.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_program.hpp"
#include "noc/model/train_launch.hpp"
#include "noc/model/train_reference.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/loop_limit.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

using namespace noc;

namespace {

// Three glyphs: full sections; none at all (a space); centres and band only. Glyph 0 also has
// the image phase's pixels (the others fall back to the band), with slopes small enough that the
// opacity clamp both passes and saturates.
struct StepCase {
    static constexpr std::uint32_t G = 3;
    std::uint32_t sections[G][3] = {{300, 200, 100}, {0, 0, 0}, {50, 0, 20}};
    std::uint32_t pixel_counts[G] = {90, 0, 0};
    std::vector<float> samples, pixels, params;
    std::vector<std::uint32_t> info, pixel_info;
    std::vector<std::vector<float>> models;
    std::vector<std::uint32_t> seed32 = {0x12345678u, 0x9abcdef0u, 0x0badf00du};
    NocTrainStep st{};
    std::uint32_t batch = 256;

    explicit StepCase(const ModelConfig& c) {
        SplitMix64 r(77);
        for (const auto& sec : sections) {
            info.insert(info.end(),
                        {static_cast<std::uint32_t>(samples.size() / 4), sec[0], sec[1], sec[2]});
            for (std::uint32_t i = 0; i < sec[0] + sec[1] + sec[2]; ++i)
                samples.insert(samples.end(),
                               {float(r.uniform()), float(r.uniform()), float(r.uniform()), 0.0f});
        }
        CacheBufferLayout layout(c, G);
        params.assign(layout.total_floats(), 0.0f);
        for (std::uint32_t g = 0; g < G; ++g) {
            models.push_back(test::random_model(c, 90 + g, 0.3));
            layout.scatter_model(g, models.back(), params);
        }
        for (std::uint32_t n : pixel_counts) {
            pixel_info.insert(pixel_info.end(), {static_cast<std::uint32_t>(pixels.size() / 4), n});
            for (std::uint32_t i = 0; i < n; ++i) {
                // Every third one a weighted texel centre (an SDF sample, negative slope).
                float w = i % 3 == 2 ? -float(0.5 + 2 * r.uniform()) : float(0.5 + 4 * r.uniform());
                pixels.insert(pixels.end(),
                              {float(r.uniform()), float(r.uniform()), float(r.uniform()), w});
            }
        }
        st.step = 7;
        st.take_centres = 118;
        st.take_near = 26;
        st.take_pixels = 80;
        st.image_weight = 0.7f;
        st.huber_beta = 0.05f; // both branches of smooth L1 occur
    }
};

struct StepResult {
    std::vector<float> grads, losses;
    TrainLaunchPlan plan;
};

StepResult run_step(Runtime& rt, const ModelConfig& c, const StepCase& k,
                    const TrainLaunchChoice& choice) {
    CacheBufferLayout layout(c, k.G), glayout(c, k.G * NOC_CHUNKS);
    auto up = [&](const auto& v) { return upload(rt, v, "train_step test", Access::ReadWrite); };
    std::vector<float> zeros(glayout.total_floats(), 0.0f);
    TrainStepBuffers b{up(k.params),
                       up(layout.transposed_weights(k.params)),
                       up(layout.directory()),
                       up(zeros),
                       up(glayout.directory()),
                       up(k.samples),
                       up(k.pixels),
                       up(glyph_step_info(k.info, k.pixel_info, k.seed32)),
                       device_buffer(rt, k.G * NOC_CHUNKS * 4, "losses")};
    TrainStepLauncher launcher(rt, training_program(rt, c), c, static_cast<int>(k.batch), choice);
    launcher.run(b, k.G, k.st);
    return {download<float>(rt, b.gradients, zeros.size(), "gradients"),
            download<float>(rt, b.losses, k.G * NOC_CHUNKS, "losses"), launcher.plan()};
}

ModelConfig narrow_deep_hashed() {
    ModelConfig d;
    d.hidden = 32;
    d.hidden_layers = 3;
    d.log2_table_size = 9; // hashed levels
    return d;
}

} // namespace

// Both launch shapes, each as the device's launch table and loop limit shape it: on a device
// that cuts loops short the step runs as several launches.
TEST_CASE("train_step's gradient equals the C++ twin's", "[model][kernel][train][portable]") {
    Runtime& rt = test::runtime();
    for (ModelConfig c : {ModelConfig{}, narrow_deep_hashed()}) {
        StepCase k(c);
        CacheBufferLayout glayout(c, k.G * NOC_CHUNKS);
        for (TrainShape shape : {TrainShape::Tile, TrainShape::WorkGroup}) {
            TrainLaunchChoice choice;
            choice.shape = shape;
            StepResult got = run_step(rt, c, k, choice);
            for (std::uint32_t g = 0; g < k.G; ++g) {
                INFO("glyph " << g << ", hidden " << c.hidden << ", " << train_shape_name(shape)
                              << " shape, " << got.plan.launches << " launches");
                std::vector<float> own(k.samples.begin() + 4 * k.info[4 * g],
                                       k.samples.begin() +
                                           4 * (k.info[4 * g] + k.sections[g][0] +
                                                k.sections[g][1] + k.sections[g][2]));
                PixelBatch px;
                px.pixels.assign(k.pixels.begin() + 4 * k.pixel_info[2 * g],
                                 k.pixels.begin() + 4 * (k.pixel_info[2 * g] + k.pixel_counts[g]));
                px.take = k.st.take_pixels;
                px.weight = k.st.image_weight;
                TrainStepReference ref =
                    reference_train_step(c, k.models[g], own, k.sections[g][0], k.sections[g][1],
                                         k.sections[g][2], k.seed32[g], k.st.step, k.batch,
                                         k.st.huber_beta, k.st.take_centres, k.st.take_near, px);
                std::vector<double> sum(c.total_params(), 0.0);
                double loss = 0;
                for (std::uint32_t q = 0; q < NOC_CHUNKS; ++q) {
                    std::vector<float> block = glayout.gather_model(g * NOC_CHUNKS + q, got.grads);
                    for (std::size_t i = 0; i < sum.size(); ++i)
                        sum[i] += block[i];
                    loss += got.losses[g * NOC_CHUNKS + q];
                }
                double scale = 0, worst = 0;
                for (double v : ref.grad)
                    scale = std::max(scale, std::fabs(v));
                for (std::size_t i = 0; i < sum.size(); ++i)
                    worst = test::worst_of(worst, std::fabs(sum[i] - ref.grad[i]));
                if (g == 1) {
                    CHECK(worst == 0); // no samples: untouched blocks and no loss
                    CHECK(loss == 0);
                    continue;
                }
                REQUIRE(scale > 0);
                CHECK(worst <= 1e-5 * scale);
                CHECK(loss == Approx(ref.loss).epsilon(1e-5));
            }
        }
    }
}

// Every gradient entry gets the same operations in the same order in both shapes (train.cl), so
// the work-group shape's work-group size, round size and split into launches change no bit.
TEST_CASE("both training launch shapes give bit-identical gradients whatever their sizes",
          "[model][kernel][train][portable]") {
    Runtime& rt = test::runtime();
    for (ModelConfig c : {ModelConfig{}, narrow_deep_hashed()}) {
        StepCase k(c);
        TrainLaunchChoice tile;
        tile.shape = TrainShape::Tile;
        const StepResult want = run_step(rt, c, k, tile);
        for (const TrainLaunchChoice& ch : test::launch_choices({1, 7, 64}, {4, 12, 32})) {
            // A work-item alone runs a round's every loop: more than a device with a loop limit
            // completes in one launch (the launcher refuses it: next test).
            if (ch.local == 1 && loop_iteration_limit(rt) > 0) continue;
            StepResult got = run_step(rt, c, k, ch);
            INFO("hidden " << c.hidden << ", " << train_shape_name(got.plan.shape) << " shape, "
                           << got.plan.local << " work-items, rounds of " << got.plan.round << ", "
                           << got.plan.launches << " launches");
            REQUIRE(got.plan.shape == *ch.shape);
            // At most what was asked (and what the device allows this kernel); small sizes as
            // asked.
            if (ch.local) CHECK(got.plan.local <= ch.local);
            if (ch.local && ch.local <= 16) CHECK(got.plan.local == ch.local);
            REQUIRE(got.grads.size() == want.grads.size());
            std::size_t differ = 0;
            for (std::size_t i = 0; i < want.grads.size(); ++i)
                differ += std::memcmp(&got.grads[i], &want.grads[i], sizeof(float)) != 0;
            CHECK(differ == 0);
            for (std::size_t i = 0; i < want.losses.size(); ++i)
                CHECK(got.losses[i] == Approx(want.losses[i]).epsilon(1e-6));
        }
    }
}

TEST_CASE("a training step is split into launches only where the device cuts loops short",
          "[model][train][portable]") {
    Runtime& rt = test::runtime();
    const ModelConfig c;
    cl::Program prog = training_program(rt, c);
    const std::uint64_t limit = loop_iteration_limit(rt);
    for (TrainShape shape : {TrainShape::Tile, TrainShape::WorkGroup}) {
        TrainLaunchChoice ch;
        ch.shape = shape;
        const TrainLaunchPlan p = TrainStepLauncher(rt, prog, c, 16384, ch).plan();
        INFO(train_shape_name(shape)
             << " shape: " << p.launches << " launches of " << p.positions << " positions");
        CHECK(p.positions % NOC_TILE == 0);
        CHECK(p.launches == (16384 / NOC_CHUNKS + p.positions - 1) / p.positions);
        if (limit == 0) {
            CHECK(p.launches == 1);
        } else {
            // Each launch's loops stay within half of the limit, by train.cl's loop count.
            const std::uint32_t unit = shape == TrainShape::Tile ? NOC_TILE : p.round;
            CHECK(p.positions * train_loop_iterations_per_sample(c, shape, p.local, p.round) <=
                  0.5 * double(limit));
            CHECK(p.positions >= unit);
            CHECK(p.launches > 1);
        }
    }
    if (limit > 0) {
        // One work-item alone cannot finish a round of the default model within the limit.
        TrainLaunchChoice lone;
        lone.shape = TrainShape::WorkGroup;
        lone.local = 1;
        try {
            TrainStepLauncher(rt, prog, c, 16384, lone);
            FAIL("a lone work-item's launch was accepted");
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::NoDevice);
            const std::string m = e.what();
            CHECK(m.find("train_step_group") != std::string::npos);
            CHECK(m.find(rt.info().name) != std::string::npos);
            CHECK(m.find("loop") != std::string::npos);
        }
    }
}

TEST_CASE("the sample choice covers the sections in the batch's shares", "[model][train]") {
    // Positions below take_centres draw centres, the next take_near draw near samples, the rest
    // band samples; an empty section falls through to the next.
    std::uint32_t counts[3] = {0, 0, 0};
    for (std::uint32_t s = 0; s < 1024; ++s) {
        std::uint32_t i = train_sample_index(5, 3, s, 870, 102, 100, 50, 25);
        REQUIRE(i < 175);
        counts[i < 100 ? 0 : i < 150 ? 1 : 2] += 1;
    }
    CHECK(counts[0] == 870);
    CHECK(counts[1] == 102);
    CHECK(counts[2] == 52);
    for (std::uint32_t s = 0; s < 64; ++s) // no near section: those positions take band samples
        CHECK(train_sample_index(5, 3, 900 + s, 870, 102, 100, 0, 25) >= 100);
    // Steps draw different samples (that the kernel draws these same ones is train_step's
    // twin test).
    int same = 0;
    for (std::uint32_t s = 0; s < 100; ++s)
        same += train_sample_index(5, 3, s, 870, 102, 100, 50, 25) ==
                train_sample_index(5, 4, s, 870, 102, 100, 50, 25);
    CHECK(same < 10);
    // The image phase: the positions after the near ones take pixels (indices past the band),
    // the rest band samples; without pixels those positions fall through to the band.
    std::uint32_t pixels = 0, band = 0;
    for (std::uint32_t s = 0; s < 1024; ++s) {
        std::uint32_t i = train_sample_index(5, 3, s, 400, 100, 100, 50, 25, 300, 40);
        REQUIRE(i < 215);
        pixels += i >= 175;
        band += i >= 150 && i < 175;
        if (s >= 500 && s < 800) CHECK(i >= 175);
    }
    CHECK(pixels == 300);
    CHECK(band == 224);
    for (std::uint32_t s = 500; s < 800; ++s)
        CHECK(train_sample_index(5, 3, s, 400, 100, 100, 50, 25, 300, 0) >= 150);
}

// train_step against its C++ twin: the kernel's gradient blocks of a glyph, summed, equal the
// double-precision gradient of the same batch — the sample choice replayed on the host — and
// the loss it reports; a glyph without samples gets nothing.
#include "support/assertions.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_program.hpp"
#include "noc/model/train_reference.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

TEST_CASE("train_step's gradient equals the C++ twin's", "[model][kernel][train]") {
    Runtime& rt = test::runtime();
    for (ModelConfig c : {ModelConfig{}, [] {
                              ModelConfig d;
                              d.hidden = 32;
                              d.hidden_layers = 3;
                              d.log2_table_size = 9; // hashed levels
                              return d;
                          }()}) {
        // Three glyphs: full sections; none at all (a space); centres and band only.
        const std::uint32_t G = 3;
        const std::uint32_t sections[G][3] = {{300, 200, 100}, {0, 0, 0}, {50, 0, 20}};
        SplitMix64 r(77);
        std::vector<float> samples;
        std::vector<std::uint32_t> info;
        for (const auto& sec : sections) {
            info.insert(info.end(),
                        {static_cast<std::uint32_t>(samples.size() / 4), sec[0], sec[1], sec[2]});
            for (std::uint32_t i = 0; i < sec[0] + sec[1] + sec[2]; ++i)
                samples.insert(samples.end(),
                               {float(r.uniform()), float(r.uniform()), float(r.uniform()), 0.0f});
        }
        CacheBufferLayout layout(c, G), glayout(c, G * NOC_CHUNKS);
        std::vector<float> params(layout.total_floats(), 0.0f);
        std::vector<std::vector<float>> models;
        for (std::uint32_t g = 0; g < G; ++g) {
            models.push_back(test::random_model(c, 90 + g, 0.3));
            layout.scatter_model(g, models.back(), params);
        }
        const std::vector<std::uint32_t> seed32 = {0x12345678u, 0x9abcdef0u, 0x0badf00du};
        const std::uint32_t step = 7, batch = 256, take_centres = 218, take_near = 26;
        const float beta = 0.05f; // both branches of smooth L1 occur
        auto up = [&](const auto& v) {
            return upload(rt, v, "train_step test", Access::ReadWrite);
        };
        std::vector<float> zeros(glayout.total_floats(), 0.0f);
        cl::Buffer bp = up(params), bpt = up(layout.transposed_weights(params)),
                   bdir = up(layout.directory()), bg = up(zeros), bgdir = up(glayout.directory()),
                   bs = up(samples), binfo = up(info), bseed = up(seed32);
        cl::Buffer bloss = device_buffer(rt, G * NOC_CHUNKS * 4, "losses");
        Kernel(rt, training_program(rt, c), "train_step")
            .launch(cl::NDRange(NOC_CHUNKS, G), cl::NDRange(1, 1), bp, bpt, bdir, bg, bgdir, bs,
                    binfo, bseed, step, batch, beta, take_centres, take_near, bloss);
        std::vector<float> grads = download<float>(rt, bg, zeros.size(), "gradients");
        std::vector<float> losses = download<float>(rt, bloss, G * NOC_CHUNKS, "losses");

        for (std::uint32_t g = 0; g < G; ++g) {
            INFO("glyph " << g << ", hidden " << c.hidden);
            std::vector<float> own(samples.begin() + 4 * info[4 * g],
                                   samples.begin() + 4 * (info[4 * g] + sections[g][0] +
                                                          sections[g][1] + sections[g][2]));
            TrainStepReference ref = reference_train_step(
                c, models[g], own, sections[g][0], sections[g][1], sections[g][2], seed32[g], step,
                batch, beta, take_centres, take_near);
            std::vector<double> sum(c.total_params(), 0.0);
            double loss = 0;
            for (std::uint32_t k = 0; k < NOC_CHUNKS; ++k) {
                std::vector<float> block = glayout.gather_model(g * NOC_CHUNKS + k, grads);
                for (std::size_t i = 0; i < sum.size(); ++i)
                    sum[i] += block[i];
                loss += losses[g * NOC_CHUNKS + k];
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
    // Steps draw different samples; the same step draws the same.
    CHECK(train_sample_index(5, 3, 10, 870, 102, 100, 50, 25) ==
          train_sample_index(5, 3, 10, 870, 102, 100, 50, 25));
    int same = 0;
    for (std::uint32_t s = 0; s < 100; ++s)
        same += train_sample_index(5, 3, s, 870, 102, 100, 50, 25) ==
                train_sample_index(5, 4, s, 870, 102, 100, 50, 25);
    CHECK(same < 10);
}

// train_step against its C++ twin: the kernel's gradient blocks of a glyph, summed, equal the
// double-precision gradient of the same batch — the sample choice replayed on the host — and
// the loss it reports, with the image phase's pixels in the batch; a glyph without samples gets
// nothing.
#include "support/assertions.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_program.hpp"
#include "noc/model/train_reference.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/loop_limit.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

TEST_CASE("train_step's gradient equals the C++ twin's", "[model][kernel][train]") {
    Runtime& rt = test::runtime();
    // A work-item runs a whole gradient chunk (batch / NOC_CHUNKS samples): more loop
    // iterations than a device with a loop limit completes (loop_limit.hpp).
    require_unlimited_loops(rt, "train_step");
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
        // The image phase's pixels: glyph 0 has some, the others none (they fall back to the
        // band). Slopes small enough that the opacity clamp both passes and saturates.
        const std::uint32_t pixel_counts[G] = {90, 0, 0};
        std::vector<float> pixels;
        std::vector<std::uint32_t> pixel_info;
        for (std::uint32_t n : pixel_counts) {
            pixel_info.insert(pixel_info.end(), {static_cast<std::uint32_t>(pixels.size() / 4), n});
            for (std::uint32_t i = 0; i < n; ++i) {
                // Every third one a weighted texel centre (an SDF sample, negative slope).
                float w = i % 3 == 2 ? -float(0.5 + 2 * r.uniform()) : float(0.5 + 4 * r.uniform());
                pixels.insert(pixels.end(),
                              {float(r.uniform()), float(r.uniform()), float(r.uniform()), w});
            }
        }
        const std::vector<std::uint32_t> seed32 = {0x12345678u, 0x9abcdef0u, 0x0badf00du};
        const std::uint32_t step = 7, batch = 256, take_centres = 118, take_near = 26,
                            take_pixels = 80;
        const float image_weight = 0.7f;
        const float beta = 0.05f; // both branches of smooth L1 occur
        auto up = [&](const auto& v) {
            return upload(rt, v, "train_step test", Access::ReadWrite);
        };
        std::vector<float> zeros(glayout.total_floats(), 0.0f);
        cl::Buffer bp = up(params), bpt = up(layout.transposed_weights(params)),
                   bdir = up(layout.directory()), bg = up(zeros), bgdir = up(glayout.directory()),
                   bs = up(samples), binfo = up(info), bpx = up(pixels), bpinfo = up(pixel_info),
                   bseed = up(seed32);
        cl::Buffer bloss = device_buffer(rt, G * NOC_CHUNKS * 4, "losses");
        Kernel(rt, training_program(rt, c), "train_step")
            .launch(cl::NDRange(NOC_CHUNKS, G), cl::NDRange(1, 1), bp, bpt, bdir, bg, bgdir, bs,
                    binfo, bpx, bpinfo, bseed, step, batch, beta, take_centres, take_near,
                    take_pixels, image_weight, bloss);
        std::vector<float> grads = download<float>(rt, bg, zeros.size(), "gradients");
        std::vector<float> losses = download<float>(rt, bloss, G * NOC_CHUNKS, "losses");

        for (std::uint32_t g = 0; g < G; ++g) {
            INFO("glyph " << g << ", hidden " << c.hidden);
            std::vector<float> own(samples.begin() + 4 * info[4 * g],
                                   samples.begin() + 4 * (info[4 * g] + sections[g][0] +
                                                          sections[g][1] + sections[g][2]));
            PixelBatch px;
            px.pixels.assign(pixels.begin() + 4 * pixel_info[2 * g],
                             pixels.begin() + 4 * (pixel_info[2 * g] + pixel_counts[g]));
            px.take = take_pixels;
            px.weight = image_weight;
            TrainStepReference ref = reference_train_step(
                c, models[g], own, sections[g][0], sections[g][1], sections[g][2], seed32[g], step,
                batch, beta, take_centres, take_near, px);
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

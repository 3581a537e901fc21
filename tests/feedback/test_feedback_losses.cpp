// The losses and the texel Adam of image feedback against their C++ twins.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/feedback/feedback_losses.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/random.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {
std::vector<float> uniform(std::size_t n, std::uint64_t seed) {
    SplitMix64 r(seed);
    std::vector<float> v(n);
    for (float& x : v)
        x = static_cast<float>(r.uniform());
    return v;
}
} // namespace

TEST_CASE("smooth_l1_rows and texel_adam match their C++ twins", "[feedback][portable]") {
    Runtime& rt = test::runtime();
    FeedbackKernels k(rt);
    const std::uint32_t w = 37, h = 11, n = w * h;
    std::vector<float> a = uniform(n, 1), b = uniform(n, 2), start = uniform(n, 3);
    for (double beta : {1.0, 0.05}) { // both branches of smooth L1 at 0.05
        INFO("beta " << beta);
        for (bool acc : {false, true}) {
            cl::Buffer ba = upload(rt, a, "a"), bb = upload(rt, b, "b");
            cl::Buffer g = upload(rt, start, "grad", Access::ReadWrite);
            LossRows rows;
            k.smooth_l1(ba, bb, w, h, beta, 0.3, acc, g, rows);
            double loss = k.sum_rows(rows);
            std::vector<double> want(start.begin(), start.end());
            double want_loss = smooth_l1_reference(a, b, beta, 0.3, acc, want);
            CHECK(loss == Approx(want_loss).epsilon(1e-5));
            CHECK(test::max_abs_diff(download<float>(rt, g, n, "grad"),
                                     std::vector<float>(want.begin(), want.end())) <= 1e-6);
        }
    }
    // Three Adam steps on texels, clamped to [0, 1].
    std::vector<float> tex = uniform(n, 4), m(n, 0.0f), v(n, 0.0f);
    cl::Buffer bt = upload(rt, tex, "tex", Access::ReadWrite);
    AdamSettings adam;
    AdamMoments moments(rt, n, adam, "texel moments");
    for (int t = 1; t <= 3; ++t) {
        std::vector<float> grad = uniform(n, 10 + t);
        for (float& x : grad)
            x = (x - 0.5f) * 4;
        k.texel_adam(bt, moments, upload(rt, grad, "grad"), n, 0.2);
        CHECK(moments.steps() == t);
        texel_adam_reference(tex, m, v, std::vector<double>(grad.begin(), grad.end()), 0.2, t,
                             adam);
    }
    std::vector<float> got = download<float>(rt, bt, n, "tex");
    CHECK(test::max_abs_diff(got, tex) <= 1e-5);
    int clamped = 0;
    for (float x : got)
        clamped += x == 0.0f || x == 1.0f;
    CHECK(clamped > 0); // steps of 0.2 push some texels out of range: the clamp acted
}

TEST_CASE("mask_texels matches its C++ twin", "[feedback][portable]") {
    Runtime& rt = test::runtime();
    FeedbackKernels k(rt);
    const std::uint32_t n = 301;
    std::vector<float> start = uniform(n, 4);
    std::vector<std::uint8_t> masks(n);
    for (std::uint32_t i = 0; i < n; ++i)
        masks[i] = static_cast<std::uint8_t>(i * 7 % 3);
    for (bool gradient : {false, true}) {
        INFO((gradient ? "gradient" : "texture"));
        cl::Buffer t = upload(rt, start, "texels", Access::ReadWrite);
        k.mask_texels(t, upload(rt, masks, "masks"), n, gradient);
        std::vector<float> want = start;
        mask_texels_reference(want, masks, gradient);
        CHECK(download<float>(rt, t, n, "texels") == want);
        for (std::uint32_t i = 0; i < n; ++i)
            if (masks[i] == mask_byte(MaskState::Band))
                CHECK(want[i] == start[i]);
            else
                CHECK(want[i] ==
                      (!gradient && masks[i] == mask_byte(MaskState::Interior) ? 1.0f : 0.0f));
    }
}

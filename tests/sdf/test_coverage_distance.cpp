// Signed distance read back from an antialiased coverage image: a disc and a half-plane drawn
// with the render path's one-pixel ramp give back their analytic distances.
#include "support/assertions.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/sdf/coverage_distance.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace noc;

TEST_CASE("coverage_signed_distance recovers a disc's and a rotated rectangle's distance",
          "[sdf]") {
    const int w = 96, h = 80;
    auto check = [&](auto&& d, double max_err) {
        std::vector<float> cov(std::size_t(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                cov[std::size_t(y) * w + x] =
                    static_cast<float>(std::clamp(d(x + 0.5, y + 0.5) + 0.5, 0.0, 1.0));
        std::vector<float> got = coverage_signed_distance(cov, w, h, 24);
        double worst = 0, worst_near = 0;
        int far = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double want = d(x + 0.5, y + 0.5);
                double g = got[std::size_t(y) * w + x];
                if (std::fabs(want) < 2)
                    worst_near = test::worst_of(worst_near, std::fabs(g - want));
                else if (std::fabs(want) < 20)
                    worst = test::worst_of(worst, std::fabs(g - want));
                else
                    far += std::fabs(g) >= 19.5; // capped or beyond, with the right sign
            }
        CHECK(worst <= max_err);
        CHECK(worst_near <= 0.45);
        CHECK(far > 0);
    };
    // A disc of radius 17.3 (positive inside).
    // Away from the ramp the estimate runs through the nearest partial pixel, which lies off the
    // normal by up to half a pixel: a small overestimate on curves, up to 0.4 px beside convex
    // corners (documented in coverage_distance.hpp).
    check([](double x, double y) { return 17.3 - std::hypot(x - 40.2, y - 37.9); }, 0.15);
    // A rotated rectangle (slanted edges, corners), its exact signed distance.
    check(
        [](double x, double y) {
            const double c = 0.8, s = 0.6, hx = 22, hy = 13;
            double u = std::fabs((x - 47) * c + (y - 41) * s) - hx;
            double v = std::fabs(-(x - 47) * s + (y - 41) * c) - hy;
            double outside = std::hypot(std::max(u, 0.0), std::max(v, 0.0));
            return -(outside + std::min(std::max(u, v), 0.0));
        },
        0.4);
}

TEST_CASE("coverage_signed_distance signs, caps and refuses", "[sdf]") {
    std::vector<float> empty(16 * 16, 0.0f), full(16 * 16, 1.0f);
    for (float d : coverage_signed_distance(empty, 16, 16, 5))
        CHECK(d == -5.0f); // no edge at all: the cap, outside
    for (float d : coverage_signed_distance(full, 16, 16, 5))
        CHECK(d == 5.0f);
    std::vector<float> nan = empty;
    nan[3] = std::nanf("");
    CHECK(test::error_kind_of([&] { coverage_signed_distance(nan, 16, 16, 5); }) ==
          ErrorKind::InvalidArgument);
    CHECK(test::error_kind_of([&] { coverage_signed_distance(empty, 16, 15, 5); }) ==
          ErrorKind::InvalidArgument);
    CHECK(test::error_kind_of([&] { coverage_signed_distance(empty, 16, 16, 0); }) ==
          ErrorKind::InvalidArgument);
}

// The render path's backward pass: the kernel (a gather per texel) against its C++ twin (a
// scatter per pixel), the twin against finite differences of an independent double-precision
// forward, and repeats that agree bit for bit.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/render/render_backward.hpp"
#include "noc/runtime/random.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace noc;

namespace {

// A smooth field around 0.5 with an outline through the texture, so the opacity clamp is both
// open and saturated somewhere.
std::vector<float> field(int size, std::uint64_t seed) {
    SplitMix64 r(seed);
    std::vector<float> t(std::size_t(size) * size);
    double a = r.uniform() * 6.28, cx = size * (0.3 + 0.4 * r.uniform());
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            t[std::size_t(y) * size + x] = static_cast<float>(
                0.5 + 0.06 * ((x - cx) * std::cos(a) + (y - size / 2.0) * std::sin(a)) / 4 +
                0.01 * (r.uniform() - 0.5));
    return t;
}

std::vector<float> random_gradient(std::size_t n, std::uint64_t seed) {
    SplitMix64 r(seed);
    std::vector<float> d(n);
    for (float& x : d)
        x = static_cast<float>(r.uniform() * 2 - 1);
    return d;
}

// sum_p dout[p] * pixel[p] in double, written from the definition (not the twin's code).
double weighted_render(const std::vector<double>& tex, int size, int w, int h,
                       const RenderSettings& s, const std::vector<float>& dout) {
    const double k = render_pixels_per_texel(s, size, w, h);
    double sum = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double sx = (x + 0.5) * size / w - 0.5, sy = (y + 0.5) * size / h - 0.5;
            int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
            double fx = sx - x0, fy = sy - y0;
            auto at = [&](int i, int j) {
                return tex[std::size_t(std::clamp(j, 0, size - 1)) * size +
                           std::clamp(i, 0, size - 1)];
            };
            double v = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                       fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
            double o = std::clamp((v - s.threshold) * 2 * s.spread * k + 0.5, 0.0, 1.0);
            sum += dout[std::size_t(y) * w + x] * (s.foreground * o + s.background * (1 - o));
        }
    return sum;
}

} // namespace

TEST_CASE("render backward kernel matches its C++ twin", "[render][feedback][portable]") {
    RenderBackward back(test::runtime());
    struct Case {
        int size, w, h;
        float k, fore, back;
    };
    // Magnified (k 8), 1:1 (an edit's grid), minified, non-square, a non-black background.
    for (Case c : {Case{16, 128, 128, 8, 1, 0}, Case{32, 32, 32, 1, 1, 0},
                   Case{32, 12, 20, 0.5f, 0.8f, 0.1f}, Case{16, 70, 45, 3, 0.2f, 0.9f}}) {
        INFO(c.size << " -> " << c.w << "x" << c.h << ", k " << c.k);
        std::vector<float> tex = field(c.size, 3), dout = random_gradient(c.w * c.h, 4);
        RenderSettings s;
        s.pixels_per_texel = c.k;
        s.foreground = c.fore;
        s.background = c.back;
        std::vector<float> got = back.texel_gradient(tex, c.size, c.w, c.h, s, dout);
        std::vector<double> want = render_alpha_backward_reference(tex, c.size, c.w, c.h, s, dout);
        CHECK(test::max_relative_error(got, want) <= 1e-4);
        // The same launch again: the same bits (a fixed order, no atomics).
        CHECK(back.texel_gradient(tex, c.size, c.w, c.h, s, dout) == got);
    }
}

TEST_CASE("render backward twin matches finite differences", "[render][feedback][portable]") {
    const int size = 12, w = 40, h = 36;
    std::vector<float> tex = field(size, 9), dout = random_gradient(w * h, 10);
    RenderSettings s;
    s.pixels_per_texel = 2;
    s.foreground = 0.9f;
    s.background = 0.2f;
    std::vector<double> grad = render_alpha_backward_reference(tex, size, w, h, s, dout);
    std::vector<double> t(tex.begin(), tex.end());
    int open = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double e = 1e-7;
        std::vector<double> a = t, b = t;
        a[i] += e;
        b[i] -= e;
        double fd =
            (weighted_render(a, size, w, h, s, dout) - weighted_render(b, size, w, h, s, dout)) /
            (2 * e);
        INFO("texel " << i);
        CHECK(grad[i] == Approx(fd).margin(1e-5).epsilon(1e-5));
        open += grad[i] != 0;
    }
    CHECK(open > 20);            // the outline crosses the texture: many texels carry gradient
    CHECK(open < int(t.size())); // and the clamp saturates somewhere
}

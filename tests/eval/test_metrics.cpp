#include "noc/eval/metrics.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

TEST_CASE("RMSE and PSNR by hand", "[metrics]") {
    std::vector<float> a = {0.0f, 0.5f, 1.0f, 0.25f};
    std::vector<float> b = {0.1f, 0.5f, 0.9f, 0.25f};
    // squared errors 0.01, 0, 0.01, 0 -> mean 0.005
    CHECK(rmse(a, b) == Approx(std::sqrt(0.005)).epsilon(1e-6));
    CHECK(psnr(a, b) == Approx(10 * std::log10(1 / 0.005)).epsilon(1e-6)); // 23.0103 dB
    CHECK(psnr(a, a) == 100.0);
    CHECK_THROWS_AS(rmse(a, {0.0f}), Error);
}

TEST_CASE("SSIM by hand", "[metrics]") {
    const int n = 11; // exactly one window
    std::vector<float> x(n * n), y(n * n), c1(n * n, 0.2f), c2(n * n, 0.6f);
    for (int i = 0; i < n * n; ++i)
        x[i] = static_cast<float>((i * 37) % 11) / 10.0f;
    CHECK(ssim(x, x, n, n) == Approx(1.0).epsilon(1e-12));
    // Constant images: variances and covariance vanish, SSIM = (2 m1 m2 + C1) / (m1² + m2² + C1).
    double C1 = 1e-4;
    CHECK(ssim(c1, c2, n, n) == Approx((2 * 0.2 * 0.6 + C1) / (0.04 + 0.36 + C1)).epsilon(1e-6));
    // Adding a constant keeps the structure: SSIM = luminance term with equal variances.
    for (int i = 0; i < n * n; ++i)
        y[i] = x[i] + 0.1f;
    CHECK(ssim(x, y, n, n) < 1.0);
    CHECK(ssim(x, y, n, n) > 0.9);
    // Inverting the structure gives a negative SSIM.
    for (int i = 0; i < n * n; ++i)
        y[i] = 1.0f - x[i];
    CHECK(ssim(x, y, n, n) < 0.0);
    CHECK_THROWS_AS(ssim(std::vector<float>(100), std::vector<float>(100), 10, 10), Error);
}

TEST_CASE("metrics refuse non-finite images", "[metrics]") {
    // A NaN image once scored 100 dB: rmse(NaN) compared false against 0 and psnr capped it.
    std::vector<float> good(121, 0.5f), nan = good, inf = good;
    nan[60] = std::nanf("");
    inf[3] = INFINITY;
    for (const std::vector<float>* bad : {&nan, &inf}) {
        CHECK_THROWS_WITH(psnr(good, *bad), Catch::Contains("non-finite"));
        CHECK_THROWS_WITH(rmse(*bad, good), Catch::Contains("non-finite"));
        CHECK_THROWS_AS(ssim(good, *bad, 11, 11), Error);
        CHECK_THROWS_AS(score_images(*bad, good, 11, 11), Error);
    }
}

namespace {
// SSIM after Wang et al. written out directly: every 11x11 window's Gaussian-weighted
// statistics summed in 2D (no separable filtering), averaged over the windows inside.
double direct_ssim(const std::vector<float>& a, const std::vector<float>& b, int w, int h) {
    double g[11], sum = 0;
    for (int i = 0; i < 11; ++i)
        sum += g[i] = std::exp(-double((i - 5) * (i - 5)) / (2 * 1.5 * 1.5));
    const double C1 = 1e-4, C2 = 9e-4; // (0.01 L)^2, (0.03 L)^2 with L = 1
    double total = 0;
    int windows = 0;
    for (int y = 0; y + 11 <= h; ++y)
        for (int x = 0; x + 11 <= w; ++x) {
            double mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
            for (int j = 0; j < 11; ++j)
                for (int i = 0; i < 11; ++i) {
                    double wt = g[i] * g[j] / (sum * sum);
                    double p = a[(y + j) * w + x + i], q = b[(y + j) * w + x + i];
                    mx += wt * p, my += wt * q, xx += wt * p * p, yy += wt * q * q,
                        xy += wt * p * q;
                }
            double vx = xx - mx * mx, vy = yy - my * my, cxy = xy - mx * my;
            total +=
                ((2 * mx * my + C1) * (2 * cxy + C2)) / ((mx * mx + my * my + C1) * (vx + vy + C2));
            ++windows;
        }
    return total / windows;
}
} // namespace

TEST_CASE("SSIM equals a direct evaluation of its definition", "[metrics]") {
    // Structured images with moderate contrast, where both constants matter.
    const int w = 23, h = 17;
    std::vector<float> a(w * h), b(w * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            a[y * w + x] = float(0.5 + 0.08 * std::sin(0.7 * x) * std::cos(0.4 * y));
            b[y * w + x] = float(0.5 + 0.06 * std::sin(0.7 * x + 0.3) * std::cos(0.4 * y) +
                                 0.02 * ((x * 7 + y * 3) % 5) / 5.0);
        }
    CHECK(ssim(a, b, w, h) == Approx(direct_ssim(a, b, w, h)).epsilon(1e-9));
    CHECK(ssim(a, b, w, h) < 0.99);
}

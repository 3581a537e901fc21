#include "noc/eval/metrics.hpp"

#include "noc/runtime/errors.hpp"

#include <cmath>
#include <string>

namespace noc {

namespace {

// A non-finite pixel has no distance to anything: scoring it would print a number (a NaN image
// once scored 100 dB) where there is none.
void check_same(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size() || a.empty())
        throw Error(ErrorKind::InvalidArgument, "metrics: images differ in size or are empty");
    for (const std::vector<float>* img : {&a, &b})
        for (std::size_t i = 0; i < img->size(); ++i)
            if (!std::isfinite((*img)[i]))
                throw Error(ErrorKind::InvalidArgument,
                            std::string("metrics: the ") + (img == &a ? "first" : "second") +
                                " image holds a non-finite value at pixel " + std::to_string(i));
}

} // namespace

double rmse(const std::vector<float>& a, const std::vector<float>& b) {
    check_same(a, b);
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        double d = double(a[i]) - b[i];
        s += d * d;
    }
    return std::sqrt(s / double(a.size()));
}

double psnr(const std::vector<float>& a, const std::vector<float>& b) {
    double e = rmse(a, b);
    if (e == 0) return 100.0;
    return std::min(100.0, 20.0 * std::log10(1.0 / e));
}

double ssim(const std::vector<float>& a, const std::vector<float>& b, int w, int h) {
    check_same(a, b);
    if (w <= 0 || h <= 0 || static_cast<std::size_t>(w) * h != a.size())
        throw Error(ErrorKind::InvalidArgument, "ssim: size does not match the pixel count");
    const int R = 5; // 11×11
    if (w < 2 * R + 1 || h < 2 * R + 1)
        throw Error(ErrorKind::InvalidArgument, "ssim: images must be at least 11×11");
    double g[2 * R + 1], sum = 0;
    for (int i = -R; i <= R; ++i)
        sum += g[i + R] = std::exp(-(i * i) / (2 * 1.5 * 1.5));
    for (double& v : g)
        v /= sum;
    const double C1 = 0.01 * 0.01, C2 = 0.03 * 0.03;
    // Separable filtering of x, y, x², y², xy: rows first into temporaries.
    const int ow = w - 2 * R;
    std::vector<double> t[5];
    for (auto& v : t)
        v.assign(static_cast<std::size_t>(ow) * h, 0.0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < ow; ++x) {
            double s[5] = {0, 0, 0, 0, 0};
            for (int k = 0; k < 2 * R + 1; ++k) {
                std::size_t i = static_cast<std::size_t>(y) * w + x + k;
                double p = a[i], q = b[i];
                s[0] += g[k] * p;
                s[1] += g[k] * q;
                s[2] += g[k] * p * p;
                s[3] += g[k] * q * q;
                s[4] += g[k] * p * q;
            }
            for (int c = 0; c < 5; ++c)
                t[c][static_cast<std::size_t>(y) * ow + x] = s[c];
        }
    double total = 0;
    const int oh = h - 2 * R;
    for (int y = 0; y < oh; ++y)
        for (int x = 0; x < ow; ++x) {
            double s[5] = {0, 0, 0, 0, 0};
            for (int k = 0; k < 2 * R + 1; ++k)
                for (int c = 0; c < 5; ++c)
                    s[c] += g[k] * t[c][static_cast<std::size_t>(y + k) * ow + x];
            double mx = s[0], my = s[1];
            double vx = s[2] - mx * mx, vy = s[3] - my * my, cxy = s[4] - mx * my;
            total +=
                ((2 * mx * my + C1) * (2 * cxy + C2)) / ((mx * mx + my * my + C1) * (vx + vy + C2));
        }
    return total / (double(ow) * oh);
}

QualityScores score_images(const std::vector<float>& c, const std::vector<float>& r, int w, int h) {
    QualityScores q;
    q.rmse = rmse(c, r);
    q.psnr = psnr(c, r);
    q.ssim = ssim(c, r, w, h);
    return q;
}

} // namespace noc

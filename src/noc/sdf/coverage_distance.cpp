#include "noc/sdf/coverage_distance.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace noc {

namespace {

// A point near the contour and its own signed distance (positive inside): a pixel with partial
// coverage, or a crossing of 0.5 between two neighbours (on the contour).
struct EdgePoint {
    float x, y, d;
};

bool partial(float c) {
    return c > 1e-4f && c < 1.0f - 1e-4f;
}

} // namespace

std::vector<float> coverage_signed_distance(const std::vector<float>& cov, int w, int h,
                                            double max_distance) {
    if (w < 1 || h < 1 || w > 8192 || h > 8192 || cov.size() != std::size_t(w) * h ||
        !(max_distance > 0 && max_distance <= 1e6))
        throw Error(ErrorKind::InvalidArgument,
                    "coverage distance: an image of " + std::to_string(w) + "x" +
                        std::to_string(h) + " with " + std::to_string(cov.size()) + " values");
    for (float c : cov)
        if (!std::isfinite(c))
            throw Error(ErrorKind::InvalidArgument, "coverage distance: a non-finite value");
    auto at = [&](int x, int y) {
        return std::clamp(cov[std::size_t(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)],
                          0.0f, 1.0f);
    };
    // Edge points, bucketed in cells of `cell` pixels so a query looks only at nearby cells.
    const int cell = 16;
    const int cw = (w + cell - 1) / cell, ch = (h + cell - 1) / cell;
    std::vector<std::vector<EdgePoint>> buckets(std::size_t(cw) * ch);
    auto add = [&](float x, float y, float d) {
        int bx = std::clamp(int(x) / cell, 0, cw - 1), by = std::clamp(int(y) / cell, 0, ch - 1);
        buckets[std::size_t(by) * cw + bx].push_back({x, y, d});
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float c = at(x, y);
            const float fx = static_cast<float>(x) + 0.5f, fy = static_cast<float>(y) + 0.5f;
            if (partial(c)) add(fx, fy, c - 0.5f);
            // Crossings of 0.5 between right and lower neighbours that are both saturated (an
            // edge exactly on the pixel boundary) or both partial.
            const int nx[2] = {x + 1, x}, ny[2] = {y, y + 1};
            for (int k = 0; k < 2; ++k) {
                if (nx[k] >= w || ny[k] >= h) continue;
                float e = at(nx[k], ny[k]);
                if ((c - 0.5f) * (e - 0.5f) >= 0 || partial(c) != partial(e)) continue;
                float t = (0.5f - c) / (e - c);
                add(fx + t * static_cast<float>(nx[k] - x), fy + t * static_cast<float>(ny[k] - y),
                    0.0f);
            }
        }
    const int reach = static_cast<int>(std::ceil(max_distance / cell)) + 1;
    std::vector<float> out(cov.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float c = at(x, y);
            std::size_t i = std::size_t(y) * w + x;
            if (partial(c)) {
                out[i] = c - 0.5f;
                continue;
            }
            const double px = x + 0.5, py = y + 0.5;
            // Through an edge point p of distance d_p, the contour lies |q - p| - d_p away from an
            // outside q (|q - p| + d_p from an inside one), exactly when q lies on p's normal: the
            // smallest such value over nearby points.
            const bool in = c >= 0.5f;
            double best = max_distance;
            const int bx = x / cell, by = y / cell;
            for (int j = std::max(0, by - reach); j <= std::min(ch - 1, by + reach); ++j)
                for (int k = std::max(0, bx - reach); k <= std::min(cw - 1, bx + reach); ++k)
                    for (const EdgePoint& e : buckets[std::size_t(j) * cw + k]) {
                        double v =
                            std::hypot(double(e.x) - px, double(e.y) - py) + (in ? e.d : -e.d);
                        best = std::min(best, v);
                    }
            const float d = static_cast<float>(std::max(best, 0.0));
            out[i] = in ? d : -d;
        }
    return out;
}

} // namespace noc

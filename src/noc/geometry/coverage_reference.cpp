#include "noc/geometry/coverage_reference.hpp"

#include "noc/geometry/winding.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace noc {

namespace {

// Adds the length of [a, b] (pixel units) falling into each pixel of one row.
void add_interval(std::vector<double>& row, double a, double b, double weight) {
    int w = static_cast<int>(row.size());
    a = std::max(a, 0.0);
    b = std::min(b, static_cast<double>(w));
    if (b <= a) return;
    int ia = static_cast<int>(std::floor(a)), ib = static_cast<int>(std::floor(b));
    if (ia == ib) {
        row[ia] += (b - a) * weight;
        return;
    }
    row[ia] += (ia + 1 - a) * weight;
    for (int i = ia + 1; i < ib; ++i)
        row[i] += weight;
    if (ib < w) row[ib] += (b - ib) * weight;
}

} // namespace

std::vector<float> coverage_reference(const PreparedShape& shape, int tex_size, int out_w,
                                      int out_h, int subrows) {
    if (tex_size < 1 || out_w < 1 || out_h < 1 || out_w > 65536 || out_h > 65536 || subrows < 1 ||
        subrows > 4096)
        throw Error(ErrorKind::InvalidArgument, "coverage_reference: sizes out of range");
    std::vector<float> out(static_cast<std::size_t>(out_w) * out_h, 0.0f);
    std::vector<double> row(out_w);
    std::vector<std::pair<double, int>> xs;
    double px_per_texel_x = double(out_w) / tex_size;
    double texel_per_px_y = double(tex_size) / out_h;
    double weight = 1.0 / subrows;
    for (int y = 0; y < out_h; ++y) {
        std::fill(row.begin(), row.end(), 0.0);
        for (int k = 0; k < subrows; ++k) {
            double ty = tex_size - (y + (k + 0.5) / subrows) * texel_per_px_y;
            xs.clear();
            for (const PreparedSegment& s : shape.segments) {
                double x;
                int dir;
                if (ray_crossing(s, ty, x, dir)) xs.push_back({x * px_per_texel_x, dir});
            }
            if (xs.empty()) continue;
            std::sort(xs.begin(), xs.end());
            int w = 0;
            for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
                w += xs[i].second;
                bool in = shape.fill_rule == FillRule::EvenOdd ? (w & 1) != 0 : w != 0;
                if (in) add_interval(row, xs[i].first, xs[i + 1].first, weight);
            }
        }
        for (int x = 0; x < out_w; ++x)
            out[static_cast<std::size_t>(y) * out_w + x] =
                static_cast<float>(std::clamp(row[x], 0.0, 1.0));
    }
    return out;
}

} // namespace noc

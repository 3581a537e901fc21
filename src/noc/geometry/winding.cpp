#include "noc/geometry/winding.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

bool ray_crossing(const PreparedSegment& s, double y, double& x, int& dir) {
    double y0 = s.p0.y, y1 = s.p2.y;
    if (y0 == y1) return false; // horizontal: never crossed by a horizontal ray
    bool up = y0 < y1;
    double lo = up ? y0 : y1, hi = up ? y1 : y0;
    if (y < lo || y >= hi) return false;
    double t;
    if (!s.quadratic) {
        t = (y - y0) / (y1 - y0);
    } else {
        double a = y0 - 2 * s.p1.y + y1, b = 2 * (s.p1.y - y0), c = y0 - y;
        if (std::fabs(a) < 1e-12 * std::fabs(b)) {
            t = -c / b;
        } else {
            double q = -0.5 * (b + std::copysign(std::sqrt(std::max(b * b - 4 * a * c, 0.0)), b));
            double t1 = q / a, t2 = q != 0 ? c / q : t1;
            // The monotone piece has exactly one root in [0, 1]; take the one closest to it.
            auto outside = [](double v) { return v < 0 ? -v : (v > 1 ? v - 1 : 0); };
            t = outside(t1) <= outside(t2) ? t1 : t2;
        }
    }
    t = std::clamp(t, 0.0, 1.0);
    double u = 1 - t;
    x = u * u * s.p0.x + 2 * u * t * s.p1.x + t * t * s.p2.x;
    dir = up ? 1 : -1;
    return true;
}

int winding_number(const PreparedShape& shape, Vec2 p) {
    int w = 0;
    for (const PreparedSegment& s : shape.segments) {
        double x;
        int dir;
        if (ray_crossing(s, p.y, x, dir) && x > p.x) w += dir;
    }
    return w;
}

bool is_filled(int winding, FillRule rule) {
    return rule == FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0;
}

bool is_filled(const PreparedShape& shape, Vec2 p) {
    return is_filled(winding_number(shape, p), shape.fill_rule);
}

} // namespace noc

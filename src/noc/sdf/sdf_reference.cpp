#include "noc/sdf/sdf_reference.hpp"

#include "noc/geometry/winding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace noc {

namespace {

// Real roots of t^3 + a t^2 + b t + c = 0; returns their count.
int solve_cubic_normed(double a, double b, double c, double r[3]) {
    double a2 = a * a;
    double q = (a2 - 3 * b) / 9;
    double rr = (a * (2 * a2 - 9 * b) + 27 * c) / 54;
    double r2 = rr * rr, q3 = q * q * q;
    double a3 = a / 3;
    if (r2 < q3) {
        double th = std::acos(std::clamp(rr / std::sqrt(q3), -1.0, 1.0));
        double m = -2 * std::sqrt(q);
        r[0] = m * std::cos(th / 3) - a3;
        r[1] = m * std::cos((th + 2 * M_PI) / 3) - a3;
        r[2] = m * std::cos((th - 2 * M_PI) / 3) - a3;
        return 3;
    }
    double A = -std::copysign(std::cbrt(std::fabs(rr) + std::sqrt(r2 - q3)), rr);
    double B = A == 0 ? 0 : q / A;
    r[0] = (A + B) - a3;
    return 1;
}

} // namespace

double segment_distance(const PreparedSegment& s, Vec2 p) {
    return segment_closest(s, p).distance;
}

SegmentClosest segment_closest(const PreparedSegment& s, Vec2 p) {
    if (!s.quadratic) {
        Vec2 d = s.p2 - s.p0;
        double dd = dot(d, d);
        double t = dd > 0 ? std::clamp(dot(p - s.p0, d) / dd, 0.0, 1.0) : 0.0;
        Vec2 e = s.p0 + t * d - p;
        return {std::sqrt(dot(e, e)), t};
    }
    // |B(t) - p|^2 is stationary where (q + 2 t A + t^2 C) . (A + t C) = 0.
    Vec2 A = s.p1 - s.p0;
    Vec2 C = s.p0 - 2.0 * s.p1 + s.p2;
    Vec2 q = s.p0 - p;
    double k3 = dot(C, C), k2 = 3 * dot(A, C), k1 = 2 * dot(A, A) + dot(q, C), k0 = dot(q, A);
    double cand[6];
    int n = 0;
    // The ends, and the projection on the chord (the start that matters for flat curves,
    // where the closed form loses precision).
    Vec2 chord = s.p2 - s.p0;
    cand[n++] = 0;
    cand[n++] = 1;
    cand[n++] = dot(p - s.p0, chord) / std::max(dot(chord, chord), 1e-300);
    if (k3 > 1e-12 * dot(A, A)) {
        double r[3];
        int m = solve_cubic_normed(k2 / k3, k1 / k3, k0 / k3, r);
        for (int i = 0; i < m; ++i)
            cand[n++] = r[i];
    }
    double best = std::numeric_limits<double>::infinity(), best_t = 0;
    for (int i = 0; i < n; ++i) {
        double t = std::clamp(cand[i], 0.0, 1.0);
        // Newton polish guards against cancellation in the closed form.
        for (int it = 0; it < 3; ++it) {
            double f = ((k3 * t + k2) * t + k1) * t + k0;
            double df = (3 * k3 * t + 2 * k2) * t + k1;
            if (df <= 0) break;
            t = std::clamp(t - f / df, 0.0, 1.0);
        }
        Vec2 e = q + (2 * t) * A + (t * t) * C;
        if (dot(e, e) < best) best = dot(e, e), best_t = t; // the first on a tie, as the kernel
    }
    return {std::sqrt(best), best_t};
}

double boundary_distance(const PreparedShape& shape, Vec2 p) {
    double best = std::numeric_limits<double>::infinity();
    for (const PreparedSegment& s : shape.segments)
        if (s.visible) best = std::min(best, segment_distance(s, p));
    return best;
}

double signed_distance(const PreparedShape& shape, Vec2 p) {
    double d = boundary_distance(shape, p);
    return is_filled(shape, p) ? d : -d;
}

SdfGrid reference_sdf_grid(const PreparedShape& shape, int size, double spread) {
    SdfGrid g;
    g.size = size;
    std::size_t n = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
    g.d.resize(n);
    g.sdf.resize(n);
    g.mask.resize(n);
    for (int row = 0; row < size; ++row)
        for (int col = 0; col < size; ++col) {
            std::size_t i = static_cast<std::size_t>(row) * size + col;
            double d = signed_distance(shape, texel_centre(col, row, size));
            g.d[i] = static_cast<float>(d);
            g.sdf[i] = static_cast<float>(normalized_sdf(d, spread));
            g.mask[i] = static_cast<std::uint8_t>(mask_state(d, spread));
        }
    return g;
}

} // namespace noc

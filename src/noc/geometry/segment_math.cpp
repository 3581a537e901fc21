#include "noc/geometry/segment_math.hpp"

#include <cmath>

namespace noc {

namespace {

Vec2 lerp(Vec2 a, Vec2 b, double t) {
    return a + t * (b - a);
}

// de Casteljau split at t; returns the left (lo) or right part.
Segment split(const Segment& s, double t, bool left) {
    int n = s.degree();
    Vec2 pts[4][4];
    for (int i = 0; i <= n; ++i)
        pts[0][i] = s.p[i];
    for (int r = 1; r <= n; ++r)
        for (int i = 0; i <= n - r; ++i)
            pts[r][i] = lerp(pts[r - 1][i], pts[r - 1][i + 1], t);
    Segment out;
    out.kind = s.kind;
    for (int i = 0; i <= n; ++i)
        out.p[i] = left ? pts[i][0] : pts[n - i][i];
    return out;
}

void add_roots_of_quadratic(double a, double b, double c, double* roots, int& n) {
    // a t^2 + b t + c = 0, roots in (0, 1) only.
    auto push = [&](double t) {
        if (t > 0 && t < 1) roots[n++] = t;
    };
    if (std::fabs(a) < 1e-300) {
        if (std::fabs(b) > 1e-300) push(-c / b);
        return;
    }
    double disc = b * b - 4 * a * c;
    if (disc < 0) return;
    double sq = std::sqrt(disc);
    double q = -0.5 * (b + (b >= 0 ? sq : -sq));
    push(q / a);
    if (q != 0) push(c / q);
}

} // namespace

Vec2 segment_point(const Segment& s, double t) {
    double u = 1 - t;
    switch (s.kind) {
    case SegmentKind::Line:
        return lerp(s.p[0], s.p[1], t);
    case SegmentKind::Quadratic:
        return (u * u) * s.p[0] + (2 * u * t) * s.p[1] + (t * t) * s.p[2];
    case SegmentKind::Cubic:
        return (u * u * u) * s.p[0] + (3 * u * u * t) * s.p[1] + (3 * u * t * t) * s.p[2] +
               (t * t * t) * s.p[3];
    }
    return s.p[0];
}

Vec2 segment_derivative(const Segment& s, double t) {
    double u = 1 - t;
    switch (s.kind) {
    case SegmentKind::Line:
        return s.p[1] - s.p[0];
    case SegmentKind::Quadratic:
        return (2 * u) * (s.p[1] - s.p[0]) + (2 * t) * (s.p[2] - s.p[1]);
    case SegmentKind::Cubic:
        return (3 * u * u) * (s.p[1] - s.p[0]) + (6 * u * t) * (s.p[2] - s.p[1]) +
               (3 * t * t) * (s.p[3] - s.p[2]);
    }
    return {};
}

Segment segment_subrange(const Segment& s, double t0, double t1) {
    if (t0 <= 0 && t1 >= 1) return s;
    Segment out = t0 > 0 ? split(s, t0, false) : s;
    if (t1 < 1) out = split(out, (t1 - t0) / (1 - t0), true);
    // Keep shared endpoints bit-identical to the exact evaluation so pieces stay connected.
    out.p[0] = t0 > 0 ? segment_point(s, t0) : s.p[0];
    out.p[out.degree()] = t1 < 1 ? segment_point(s, t1) : s.end();
    return out;
}

void add_segment_bounds(const Segment& s, Bounds& b) {
    b.add(s.start());
    b.add(s.end());
    double roots[4];
    int n = 0;
    for (int axis = 0; axis < 2; ++axis) {
        auto c = [&](int i) { return axis == 0 ? s.p[i].x : s.p[i].y; };
        n = 0;
        if (s.kind == SegmentKind::Quadratic) {
            // derivative: 2[(p1 - p0) + t (p0 - 2 p1 + p2)]
            add_roots_of_quadratic(0, c(0) - 2 * c(1) + c(2), c(1) - c(0), roots, n);
        } else if (s.kind == SegmentKind::Cubic) {
            double a = -c(0) + 3 * c(1) - 3 * c(2) + c(3);
            double bb = 2 * (c(0) - 2 * c(1) + c(2));
            double cc = c(1) - c(0);
            add_roots_of_quadratic(a, bb, cc, roots, n);
        }
        for (int i = 0; i < n; ++i)
            b.add(segment_point(s, roots[i]));
    }
}

double cubic_to_quadratic_error_bound(const Segment& c) {
    Vec2 d = c.p[3] - 3.0 * c.p[2] + 3.0 * c.p[1] - c.p[0];
    return std::sqrt(3.0) / 36.0 * std::sqrt(dot(d, d));
}

std::vector<Segment> cubic_to_quadratics(const Segment& cubic, double tolerance) {
    if (cubic.kind != SegmentKind::Cubic) return {cubic};
    // The third difference shrinks as 1/n^3 for n uniform pieces.
    double e = cubic_to_quadratic_error_bound(cubic);
    int n = 1;
    if (tolerance > 0 && e > tolerance) n = static_cast<int>(std::ceil(std::cbrt(e / tolerance)));
    if (n > 4096) n = 4096;
    std::vector<Segment> out;
    out.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        Segment piece = segment_subrange(cubic, double(i) / n, double(i + 1) / n);
        Vec2 ctrl = 0.25 * (3.0 * (piece.p[1] + piece.p[2]) - piece.p[0] - piece.p[3]);
        out.push_back(make_quadratic(piece.p[0], ctrl, piece.p[3]));
    }
    return out;
}

} // namespace noc

// The SDF kernel against truths that share none of its code: distances to curves found by dense
// sampling, the analytic distance to a union of overlapping discs, and a glyph with overlapping
// contours against its densely sampled original outline (which sees no preprocessing). A seam,
// a wrong root or a lost piece shows as an error far above these tolerances.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/geometry/segment_math.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <random>

using namespace noc;

namespace {

SdfSamples kernel_at(const PreparedShape& s, const std::vector<Vec2>& points) {
    SdfSampler sampler(test::runtime());
    DeviceShapes d = sampler.upload({&s});
    return sampler.sample_points(d, points, std::vector<std::uint32_t>(points.size(), 0));
}

// Distance from p to a quadratic by dense sampling and bisection refinement around the best
// sample: independent of the closed-form roots. `at`, when given, gets the nearest parameter.
double sampled_distance(const PreparedSegment& q, Vec2 p, double* at = nullptr) {
    double best = 1e300, bt = 0;
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
        Vec2 e = prepared_point(q, double(i) / n) - p;
        double d = std::sqrt(dot(e, e));
        if (d < best) best = d, bt = double(i) / n;
    }
    for (double h = 1.0 / n; h > 1e-13; h *= 0.5)
        for (double t : {bt - h, bt + h}) {
            if (t < 0 || t > 1) continue;
            Vec2 e = prepared_point(q, t) - p;
            double d = std::sqrt(dot(e, e));
            if (d < best) best = d, bt = t;
        }
    if (at) *at = bt;
    return best;
}

// What the OpenCL C specification allows kernels/sdf/sdf.cl's distance from p to the quadratic s
// to be off by in single precision (full profile), at the nearest parameter t (from the dense
// sampling). The spec's relative errors (OpenCL C 1.2 section 7.4, table 7.1; 3.0 "Relative Error
// as ULPs"): + - * and fma correctly rounded (0 ulp), x / y 2.5 ulp, sqrt 3 ulp, cbrt 2 ulp,
// acos 4 ulp, cos 4 ulp; one ulp is at most 2u of the value, u = FLT_EPSILON / 2 (round to
// nearest). The kernel uses only those built-ins (and fabs, fmin, fmax, clamp, copysign: exact).
// Three terms:
//  1. Input: the point reaches the kernel rounded to float, |dp| <= u |p| per coordinate.
//  2. Evaluation at the kernel's parameter: e = q + 2tA + t^2 C (q = p0 - p, A = p1 - p0,
//     C = p0 - 2 p1 + p2) takes 6 roundings of terms at most |p0| + |p| + 2|A| + |C|; then
//     sqrt(dot(e, e)): dot's 2 roundings (u on the distance) and sqrt's 3 ulp. Twice: the
//     smallest computed candidate may be another one, wrong the other way.
//  3. The parameter: the closest point is a root of g(t) = (q + 2tA + t^2 C).(A + tC)
//     = k3 t^3 + k2 t^2 + k1 t + k0. The closed form (a = k2/k3, b, c: 3 divisions; Q and R:
//     about 12 roundings; then sqrt(Q^3), R / sqrt, acos, / 3, cos, -2 sqrt(Q); or sqrt, cbrt,
//     Q / Aa) and the Newton steps (Horner: 6 roundings; k0..k3 from dot products: 4) find a
//     root of g perturbed by at most eps_g = gamma u S, S = sum |k_i| t^i, gamma those
//     roundings plus 2x each built-in's ulps (first order: each error is a relative error of
//     one intermediate that feeds the root). A parameter off by dt leaves |g| at least
//     g1 dt + g2 dt^2 / 2 + g3 dt^3 / 6 (g1, g2, g3: |g|'s derivatives at t), so dt is at most
//     where that reaches eps_g: eps_g / g1 at a simple root, cbrt(eps_g / k3) at a fold or a
//     needle's tip (g1 = g2 = 0, a triple root: the u^(2/3) behaviour of a float parameter
//     there, which is why the folded curve and the needle are worst on every device). The
//     squared distance is then off by at most 4 (g1 dt^2 / 2 + g2 dt^3 / 6 + g3 dt^4 / 24),
//     the distance by the smaller of its square root and it / (2 d).
double spec_distance_bound(const PreparedSegment& s, Vec2 p, double t) {
    constexpr double u = FLT_EPSILON / 2;
    constexpr double div_ulp = 2.5, sqrt_ulp = 3, cbrt_ulp = 2, acos_ulp = 4, cos_ulp = 4;
    auto norm = [](Vec2 v) { return std::sqrt(dot(v, v)); };
    const Vec2 A = s.p1 - s.p0, C = s.p0 - 2.0 * s.p1 + s.p2, q = s.p0 - p;
    const Vec2 pf{double(float(p.x)), double(float(p.y))};
    const double input = norm(p - pf);
    const Vec2 e = q + (2 * t) * A + (t * t) * C;
    const double d = norm(e);
    const double eval =
        2 * (6 * u * (norm(s.p0) + norm(p) + 2 * norm(A) + norm(C)) + (u + 2 * sqrt_ulp * u) * d);
    const double k3 = dot(C, C), k2 = 3 * dot(A, C), k1 = 2 * dot(A, A) + dot(q, C), k0 = dot(q, A);
    const double closed_form_ulps =
        3 * div_ulp + 2 * sqrt_ulp + std::max(acos_ulp + div_ulp + cos_ulp, cbrt_ulp + div_ulp);
    const double gamma = 12 + 6 + 4 + 2 * closed_form_ulps;
    const double S =
        std::fabs(k3) * t * t * t + std::fabs(k2) * t * t + std::fabs(k1) * t + std::fabs(k0);
    const double eps_g = gamma * u * S;
    const double g1 = std::fabs((3 * k3 * t + 2 * k2) * t + k1),
                 g2 = std::fabs(6 * k3 * t + 2 * k2), g3 = 6 * k3;
    auto lower = [&](double dt) { return g1 * dt + g2 * dt * dt / 2 + g3 * dt * dt * dt / 6; };
    double lo = 0, hi = 1e-12;
    while (lower(hi) < eps_g && hi < 1)
        hi *= 2;
    for (int i = 0; i < 100; ++i)
        (lower(0.5 * (lo + hi)) < eps_g ? lo : hi) = 0.5 * (lo + hi);
    const double dt = hi;
    const double dd2 = 4 * (g1 * dt * dt / 2 + g2 * dt * dt * dt / 6 + g3 * dt * dt * dt * dt / 24);
    const double gap = std::min(std::sqrt(dd2), d > 0 ? dd2 / (2 * d) : INFINITY);
    return input + eval + gap;
}

PreparedSegment quad(Vec2 a, Vec2 c, Vec2 b) {
    PreparedSegment q;
    q.p0 = a, q.p1 = c, q.p2 = b;
    q.quadratic = true;
    return q;
}

// A circle as n quadratic arcs (control points at r / cos(pi / n)).
void add_circle(Shape& s, Vec2 c, double r, int n) {
    Contour contour;
    for (int i = 0; i < n; ++i) {
        double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n, am = 0.5 * (a0 + a1);
        double rc = r / std::cos(M_PI / n);
        contour.segments.push_back(
            make_quadratic({c.x + r * std::cos(a0), c.y + r * std::sin(a0)},
                           {c.x + rc * std::cos(am), c.y + rc * std::sin(am)},
                           {c.x + r * std::cos(a1), c.y + r * std::sin(a1)}));
    }
    s.contours.push_back(contour);
}

struct Disc {
    Vec2 c;
    double r;
};

// The signed distance to the union of discs, positive inside. Outside: the nearest disc.
// Inside: the nearest point of the complement, which lies on a disc's circle where no other
// disc covers it, or at a corner where two circles cross.
double union_distance(const std::vector<Disc>& discs, Vec2 p) {
    auto inside_other = [&](Vec2 q, std::size_t skip) {
        for (std::size_t j = 0; j < discs.size(); ++j) {
            Vec2 e = q - discs[j].c;
            if (j != skip && dot(e, e) < discs[j].r * discs[j].r * (1 - 1e-12)) return true;
        }
        return false;
    };
    double outside = 1e300;
    bool in = false;
    for (const Disc& d : discs) {
        Vec2 e = p - d.c;
        double l = std::sqrt(dot(e, e));
        outside = std::min(outside, l - d.r);
        in = in || l < d.r;
    }
    if (!in) return -outside;
    double best = 1e300;
    for (std::size_t i = 0; i < discs.size(); ++i) {
        Vec2 e = p - discs[i].c;
        double l = std::sqrt(dot(e, e));
        Vec2 q = discs[i].c + (discs[i].r / l) * e;
        if (!inside_other(q, i)) best = std::min(best, discs[i].r - l);
    }
    for (std::size_t i = 0; i < discs.size(); ++i)
        for (std::size_t j = i + 1; j < discs.size(); ++j) {
            Vec2 d = discs[j].c - discs[i].c;
            double L = std::sqrt(dot(d, d)), ri = discs[i].r, rj = discs[j].r;
            if (L >= ri + rj || L <= std::fabs(ri - rj)) continue;
            double a = (ri * ri - rj * rj + L * L) / (2 * L), h = std::sqrt(ri * ri - a * a);
            Vec2 m = discs[i].c + (a / L) * d, n{-d.y / L, d.x / L};
            for (Vec2 corner : {m + h * n, m - h * n}) {
                bool covered = false;
                for (std::size_t k = 0; k < discs.size(); ++k) {
                    Vec2 e = corner - discs[k].c;
                    covered = covered || (k != i && k != j && dot(e, e) < discs[k].r * discs[k].r);
                }
                Vec2 e = p - corner;
                if (!covered) best = std::min(best, std::sqrt(dot(e, e)));
            }
        }
    return best;
}

} // namespace

TEST_CASE("kernel distances to degenerate quadratics match dense sampling",
          "[sdf][oracle][portable]") {
    // Each shape is one curve (its sign is meaningless, its distance is not).
    std::vector<PreparedSegment> curves = {
        quad({10, 10}, {20, 20}, {30, 30}),  // control point on the chord, at its middle
        quad({10, 10}, {12, 12}, {30, 30}),  // on the chord, off-centre: a non-uniform line
        quad({10, 10}, {40, 40}, {30, 30}),  // on the chord's extension: the curve folds back
        quad({10, 10}, {10, 10}, {30, 40}),  // control point on an end
        quad({20, 20}, {40, 50}, {20, 20}),  // both ends together: a needle
        quad({10, 30}, {32, -10}, {54, 30}), // a tight parabola (its axis is x = 32)
        quad({5, 5}, {5.0001, 32}, {5, 59}), // nearly flat, long
    };
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-20, 84);
    for (std::size_t c = 0; c < curves.size(); ++c) {
        PreparedShape s;
        s.segments = {curves[c]};
        std::vector<Vec2> pts;
        for (int i = 0; i < 300; ++i)
            pts.push_back({u(rng), u(rng)});
        // Points on the parabola's axis around its centre of curvature (several roots there),
        // points on the curve, and points far away.
        for (double y = 0; y <= 30; y += 0.5)
            pts.push_back({32, y});
        for (int i = 0; i <= 20; ++i)
            pts.push_back(prepared_point(curves[c], i / 20.0));
        pts.push_back({1000, -800});
        pts.push_back({-3000, 2500});
        SdfSamples k = kernel_at(s, pts);
        // Each point's error against what the specification allows there
        // (spec_distance_bound: rounding, built-in ulps and the parameter's conditioning).
        double worst = 0, worst_error = 0, worst_bound = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            double t = 0;
            const double truth = sampled_distance(curves[c], pts[i], &t);
            const double error = std::fabs(std::fabs(double(k.d[i])) - truth);
            const double bound = spec_distance_bound(curves[c], pts[i], t);
            if (!(error / bound <= worst)) worst_error = error, worst_bound = bound;
            worst = test::worst_of(worst, error / bound);
        }
        // Measured on PoCL: 3-5e-6 texel for ordinary and flat curves, 1.9e-5 for the folded
        // curve and 2.1e-5 for the needle; rusticl (llvmpipe): 7.0e-5 on the folded curve.
        INFO("curve " << c << ": worst error " << worst_error << " against the spec's "
                      << worst_bound << " (" << worst << " of it)");
        CHECK(worst <= 1.0);
    }
}

TEST_CASE("overlapping curved discs have the analytic union distance",
          "[sdf][oracle][overlap][portable]") {
    const std::vector<Disc> discs = {{{26, 30}, 14}, {{40, 32}, 12}, {{33, 44}, 9}};
    const int arcs = 64;
    Shape shape;
    for (const Disc& d : discs)
        add_circle(shape, d.c, d.r, arcs);
    PreparedShape p = prepare_shape(shape);
    // How far the quadratic arcs stray from the circles (measured, not assumed).
    double stray = 0;
    for (const PreparedSegment& s : p.segments)
        for (int i = 0; i <= 50; ++i) {
            Vec2 q = prepared_point(s, i / 50.0);
            double nearest = 1e300;
            for (const Disc& d : discs) {
                Vec2 e = q - d.c;
                nearest = std::min(nearest, std::fabs(std::sqrt(dot(e, e)) - d.r));
            }
            stray = std::max(stray, nearest);
        }
    REQUIRE(stray < 2e-5);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 64), off(-2, 2), angle(0, 2 * M_PI);
    std::vector<Vec2> pts;
    for (int i = 0; i < 3000; ++i)
        pts.push_back({u(rng), u(rng)});
    for (int i = 0; i < 3000; ++i) { // near the circles, where the overlap's seams would be
        const Disc& d = discs[static_cast<std::size_t>(i) % discs.size()];
        double a = angle(rng), r = d.r + off(rng);
        pts.push_back({d.c.x + r * std::cos(a), d.c.y + r * std::sin(a)});
    }
    SdfSamples k = kernel_at(p, pts);
    double worst = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
        worst = test::worst_of(worst, std::fabs(double(k.d[i]) - union_distance(discs, pts[i])));
    // Measured on PoCL: 1.3e-5 texel with the arcs 1.0e-5 from the circles.
    INFO("worst " << worst << ", arcs stray " << stray);
    CHECK(worst <= stray + 3.2e-5);
}

TEST_CASE("the data set's overlapping glyph against its sampled original outline",
          "[sdf][oracle][overlap]") {
    // EB Garamond 'g' has contours that overlap. The original outline, sampled densely and with
    // its own winding numbers, knows nothing of the preprocessing the kernel's pieces went
    // through: hidden curves, seams or dropped pieces show as errors of a tenth of a texel.
    FontFace font(test::font_path("EBGaramond-Regular.ttf"));
    PreparedGlyph g = prepare_glyph(font, U'g');
    Shape original = transform_shape(g.outline.shape, g.fit);
    std::vector<std::vector<Vec2>> rings;
    for (const Contour& c : original.contours) {
        std::vector<Vec2> ring;
        for (const Segment& s : c.segments) {
            // The control polygon is at least as long as the curve: h <= 0.01 texel.
            double len = 0;
            for (int i = 0; i < s.degree(); ++i)
                len += std::sqrt(dot(s.p[i + 1] - s.p[i], s.p[i + 1] - s.p[i]));
            int n = std::max(2, static_cast<int>(len / 0.01) + 8);
            for (int i = 0; i < n; ++i)
                ring.push_back(segment_point(s, double(i) / n));
        }
        rings.push_back(ring);
    }
    // Winding numbers of the polyline, its edges bucketed by y into bands of 1/8 texel.
    std::vector<std::pair<Vec2, Vec2>> edges;
    for (const std::vector<Vec2>& r : rings)
        for (std::size_t i = 0; i < r.size(); ++i)
            edges.push_back({r[i], r[(i + 1) % r.size()]});
    const double band_h = 0.125;
    std::vector<std::vector<std::size_t>> bands(64 * 8 + 1);
    auto band_of = [&](double y) {
        return static_cast<std::size_t>(std::clamp(std::floor(y / band_h), 0.0, 64.0 * 8));
    };
    for (std::size_t i = 0; i < edges.size(); ++i)
        for (std::size_t b = band_of(std::min(edges[i].first.y, edges[i].second.y));
             b <= band_of(std::max(edges[i].first.y, edges[i].second.y)); ++b)
            bands[b].push_back(i);
    auto winding = [&](Vec2 p) {
        int w = 0;
        for (std::size_t i : bands[band_of(p.y)]) {
            Vec2 a = edges[i].first, b = edges[i].second;
            if ((a.y <= p.y) != (b.y <= p.y)) {
                double x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if (x > p.x) w += b.y > a.y ? 1 : -1;
            }
        }
        return w;
    };
    auto on_boundary = [&](Vec2 a, Vec2 b) {
        Vec2 m = 0.5 * (a + b), d = b - a;
        double l = std::sqrt(dot(d, d));
        if (l == 0) return false;
        Vec2 n{-d.y / l * 1e-5, d.x / l * 1e-5};
        return (winding(m + n) != 0) != (winding(m - n) != 0);
    };
    // The boundary of the filled region: edges with fill on one side only. Where the contours
    // cross, an edge is visible in part: those edges (where visibility changes along a ring)
    // are classified again in 64 pieces.
    std::vector<std::pair<Vec2, Vec2>> boundary;
    std::vector<bool> vis(edges.size());
    for (std::size_t i = 0; i < edges.size(); ++i)
        vis[i] = on_boundary(edges[i].first, edges[i].second);
    for (std::size_t i = 0; i < edges.size(); ++i) {
        bool changes =
            (i > 0 && vis[i - 1] != vis[i]) || (i + 1 < edges.size() && vis[i + 1] != vis[i]);
        if (!changes) {
            if (vis[i]) boundary.push_back(edges[i]);
            continue;
        }
        Vec2 a = edges[i].first, d = edges[i].second - a;
        for (int k = 0; k < 64; ++k) {
            Vec2 p0 = a + (k / 64.0) * d, p1 = a + ((k + 1) / 64.0) * d;
            if (on_boundary(p0, p1)) boundary.push_back({p0, p1});
        }
    }
    REQUIRE(boundary.size() > 500);
    auto truth = [&](Vec2 p) {
        double best = 1e300;
        for (const auto& [a, b] : boundary) {
            Vec2 d = b - a;
            double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
            Vec2 e = a + t * d - p;
            best = std::min(best, dot(e, e));
        }
        return (winding(p) != 0 ? 1 : -1) * std::sqrt(best);
    };
    std::vector<Vec2> pts;
    for (int r = 0; r < 64; r += 2)
        for (int c = 0; c < 64; c += 2)
            pts.push_back(texel_centre(c, r, 64));
    SdfSamples k = kernel_at(g.shape, pts);
    double worst = 0;
    Vec2 worst_at;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        double e = std::fabs(double(k.d[i]) - truth(pts[i]));
        if (!(e <= worst)) worst_at = pts[i];
        worst = test::worst_of(worst, e);
    }
    // The polyline's chords cut the curves by at most h^2 k / 8 (h = 0.01 texel). Measured on
    // PoCL: 4.8e-5 texel; a seam or a lost piece would be tenths of a texel.
    INFO("worst " << worst << " at " << worst_at.x << ", " << worst_at.y);
    CHECK(worst <= 2e-4);
}

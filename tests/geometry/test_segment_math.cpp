#include "noc/geometry/segment_math.hpp"
#include "support/assertions.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace noc;

namespace {
double dist_to_polyline(const std::vector<Segment>& quads, Vec2 p) {
    double best = 1e300;
    for (const Segment& q : quads)
        for (int i = 0; i <= 2000; ++i) {
            Vec2 e = segment_point(q, i / 2000.0) - p;
            best = std::min(best, std::sqrt(dot(e, e)));
        }
    return best;
}
} // namespace

TEST_CASE("exact bounds use curve extrema, not control points", "[geometry]") {
    Shape s;
    Contour c;
    c.segments.push_back(make_quadratic({0, 0}, {1, 2}, {2, 0}));
    c.segments.push_back(make_line({2, 0}, {0, 0}));
    s.contours.push_back(c);
    Bounds b = exact_bounds(s);
    CHECK(b.y1 == Approx(1.0)); // the apex of the parabola, not the control point's 2
    CHECK(b.x0 == 0);
    CHECK(b.x1 == 2);

    Shape cs;
    Contour cc;
    cc.segments.push_back(make_cubic({0, 0}, {0, 3}, {3, 3}, {3, 0}));
    cc.segments.push_back(make_line({3, 0}, {0, 0}));
    cs.contours.push_back(cc);
    CHECK(exact_bounds(cs).y1 == Approx(2.25)); // 3 * 3/4 at t = 1/2
}

TEST_CASE("cubics become quadratics within the tolerance", "[geometry]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int trial = 0; trial < 20; ++trial) {
        Segment c =
            make_cubic({u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)});
        double tol = 1e-3;
        std::vector<Segment> q = cubic_to_quadratics(c, tol);
        REQUIRE(!q.empty());
        CHECK(q.front().p[0].x == c.p[0].x);
        CHECK(q.back().p[2].y == c.p[3].y);
        for (std::size_t i = 1; i < q.size(); ++i) {
            CHECK(q[i].p[0].x == q[i - 1].p[2].x); // connected exactly
            CHECK(q[i].p[0].y == q[i - 1].p[2].y);
        }
        double worst = 0;
        for (int i = 0; i <= 200; ++i)
            worst = test::worst_of(worst, dist_to_polyline(q, segment_point(c, i / 200.0)));
        CHECK(worst <= tol * 1.01 + 1e-5); // the polyline-sampled distance adds ~1e-5
    }
}

TEST_CASE("subranges reproduce the curve", "[geometry]") {
    Segment q = make_quadratic({0, 0}, {3, 5}, {6, -1});
    Segment part = segment_subrange(q, 0.25, 0.75);
    for (int i = 0; i <= 10; ++i) {
        Vec2 a = segment_point(part, i / 10.0);
        Vec2 b = segment_point(q, 0.25 + 0.5 * i / 10.0);
        CHECK(a.x == Approx(b.x).margin(1e-12));
        CHECK(a.y == Approx(b.y).margin(1e-12));
    }
}

// Edge colouring (msdfgen's simple method): every corner sharper than the threshold separates
// two channels, smooth contours are white, one- and two-edge teardrops are cut in thirds.
#include "noc/geometry/edge_colouring.hpp"
#include "noc/geometry/segment_math.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

int popcount(unsigned v) {
    int n = 0;
    for (; v; v &= v - 1)
        ++n;
    return n;
}

bool is_cmy(unsigned c) {
    return c == kEdgeCyan || c == kEdgeMagenta || c == kEdgeYellow;
}

// At every corner of every contour the two edges' colours share exactly one channel (they
// separate the other two); contours stay closed.
void check_corners(const ColouredShape& cs) {
    std::size_t at = 0;
    for (const Contour& c : cs.shape.contours) {
        const std::size_t m = c.segments.size();
        for (std::size_t i = 0; i < m; ++i) {
            const Segment& prev = c.segments[(i + m - 1) % m];
            const Segment& cur = c.segments[i];
            CHECK(std::hypot(prev.end().x - cur.start().x, prev.end().y - cur.start().y) < 1e-12);
            if (is_corner(segment_derivative(prev, 1), segment_derivative(cur, 0))) {
                const unsigned a = cs.colour[at + (i + m - 1) % m], b = cs.colour[at + i];
                CHECK(is_cmy(a));
                CHECK(is_cmy(b));
                CHECK(popcount(a & b) == 1);
            }
        }
        at += m;
    }
    CHECK(at == cs.colour.size());
}

} // namespace

TEST_CASE("is_corner follows msdfgen's angle test", "[geometry][edge-colouring]") {
    CHECK(is_corner({1, 0}, {0, 1}));                                    // 90 degrees
    CHECK(is_corner({1, 0}, {-1, 0.01}));                                // a cusp
    CHECK_FALSE(is_corner({1, 0}, {1, 0}));                              // straight on
    CHECK_FALSE(is_corner({1, 0}, {std::cos(0.1), std::sin(0.1)}));      // 5.7 degrees
    CHECK(is_corner({1, 0}, {std::cos(0.2), std::sin(0.2)}));            // 11.5 degrees
    CHECK_FALSE(is_corner({1, 0}, {std::cos(0.2), std::sin(0.2)}, 2.9)); // sin 2.9 = 0.24
    CHECK_FALSE(is_corner({0, 0}, {1, 0}));                              // no direction
}

TEST_CASE("a polygon's corners each separate two channels", "[geometry][edge-colouring]") {
    for (int n : {3, 4, 5, 8}) {
        Shape s;
        std::vector<Vec2> pts;
        for (int i = 0; i < n; ++i)
            pts.push_back({10 * std::cos(2 * M_PI * i / n), 10 * std::sin(2 * M_PI * i / n)});
        add_polygon(s, pts);
        add_polygon(s, {{0, 0}, {0, 1}, {1, 1}, {1, 0}}); // a second contour, clockwise
        ColouredShape cs = colour_edges(s);
        CHECK(cs.colour.size() == std::size_t(n + 4));
        check_corners(cs);
    }
}

TEST_CASE("smooth contours are white", "[geometry][edge-colouring]") {
    // A circle of four quadratics, tangent-continuous at the joins.
    Shape s;
    Contour c;
    const double k = 1.0;
    c.segments = {make_quadratic({1, 0}, {1, k}, {0, 1}), make_quadratic({0, 1}, {-1, k}, {-1, 0}),
                  make_quadratic({-1, 0}, {-1, -k}, {0, -1}),
                  make_quadratic({0, -1}, {1, -k}, {1, 0})};
    s.contours.push_back(c);
    ColouredShape cs = colour_edges(s);
    REQUIRE(cs.colour.size() == 4);
    for (unsigned col : cs.colour)
        CHECK(col == kEdgeWhite);
}

TEST_CASE("a teardrop gets two colours about its one corner", "[geometry][edge-colouring]") {
    SECTION("three or more edges: runs c0, white, c1") {
        // A corner at (0, 0), then a smooth arc of five quadratics back to it.
        Shape s;
        Contour c;
        c.segments = {
            make_quadratic({0, 0}, {2, 1}, {3, 3}), make_quadratic({3, 3}, {4, 5}, {2, 6}),
            make_quadratic({2, 6}, {0, 7}, {-2, 6}), make_quadratic({-2, 6}, {-4, 5}, {-3, 3}),
            make_quadratic({-3, 3}, {-2, 1}, {0, 0})};
        s.contours.push_back(c);
        ColouredShape cs = colour_edges(s);
        REQUIRE(cs.colour.size() == 5);
        CHECK(cs.colour[0] != kEdgeWhite);
        CHECK(cs.colour[2] == kEdgeWhite);
        CHECK(cs.colour[4] != kEdgeWhite);
        check_corners(cs);
    }
    SECTION("one edge: cut in thirds") {
        Shape s;
        Contour c;
        c.segments = {make_cubic({0, 0}, {4, 4}, {-4, 4}, {0, 0})};
        s.contours.push_back(c);
        ColouredShape cs = colour_edges(s);
        REQUIRE(cs.shape.contours[0].segments.size() == 3);
        CHECK(cs.colour[1] == kEdgeWhite);
        check_corners(cs);
        // The thirds are pieces of the one cubic.
        const Segment& mid = cs.shape.contours[0].segments[1];
        Vec2 a = segment_point(mid, 0), b = segment_point(c.segments[0], 1.0 / 3);
        CHECK(std::hypot(a.x - b.x, a.y - b.y) < 1e-12);
    }
    SECTION("two edges: six parts") {
        // A line up the left side, then a cubic leaving upwards (smooth there) and coming back
        // to the start from the right (a corner).
        Shape s;
        Contour c;
        c.segments = {make_line({0, 0}, {0, 2}), make_cubic({0, 2}, {0, 4}, {4, 0}, {0, 0})};
        s.contours.push_back(c);
        ColouredShape cs = colour_edges(s);
        REQUIRE(cs.shape.contours[0].segments.size() == 6);
        CHECK(cs.colour[2] == kEdgeWhite);
        CHECK(cs.colour[3] == kEdgeWhite);
        check_corners(cs);
    }
}

TEST_CASE("two corners on two edges: a lens", "[geometry][edge-colouring]") {
    Shape s;
    Contour c;
    c.segments = {make_quadratic({0, 0}, {1, -1}, {2, 0}), make_quadratic({2, 0}, {1, 1}, {0, 0})};
    s.contours.push_back(c);
    ColouredShape cs = colour_edges(s);
    REQUIRE(cs.colour.size() == 2);
    check_corners(cs);
}

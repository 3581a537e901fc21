// Edge colouring (msdfgen's simple method): every corner sharper than the threshold separates
// two channels, smooth contours are white, one- and two-edge teardrops are cut in thirds.
#include "noc/geometry/edge_colouring.hpp"
#include "noc/geometry/segment_math.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/geometry/visible_outline.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <optional>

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

TEST_CASE("overlapping contours: the visible outline's crossings are coloured corners",
          "[geometry][edge-colouring]") {
    // Two overlapping squares: their union's boundary (nonzero) is one contour of eight pieces,
    // two of its corners where the squares' edges cross.
    Shape s;
    add_polygon(s, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});
    add_polygon(s, {{1, 1}, {3, 1}, {3, 3}, {1, 3}});
    std::optional<Shape> outline = visible_outline(prepare_shape(s), 1e-9);
    REQUIRE(outline);
    REQUIRE(outline->contours.size() == 1);
    CHECK(outline->contours[0].segments.size() == 8);
    ColouredShape cs = colour_edges(*outline);
    check_corners(cs);
    // Fill on the left: the union runs counter-clockwise (positive area).
    double area = 0;
    for (const Segment& seg : outline->contours[0].segments)
        area += cross(seg.start(), seg.end());
    CHECK(area / 2 == Approx(7));
    // A ring keeps its hole as a second contour, turned clockwise.
    Shape ring;
    add_polygon(ring, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
    add_polygon(ring, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}); // same direction: even-odd makes the hole
    ring.fill_rule = FillRule::EvenOdd;
    std::optional<Shape> r = visible_outline(prepare_shape(ring), 1e-9);
    REQUIRE(r);
    REQUIRE(r->contours.size() == 2);
    double total = 0;
    for (const Contour& c : r->contours)
        for (const Segment& seg : c.segments)
            total += cross(seg.start(), seg.end()) / 2;
    CHECK(total == Approx(16 - 4));
    // A clockwise square (TrueType's direction) stays clockwise, from the same start.
    Shape cw;
    add_polygon(cw, {{0, 0}, {0, 2}, {2, 2}, {2, 0}});
    std::optional<Shape> c = visible_outline(prepare_shape(cw), 1e-9);
    REQUIRE(c);
    REQUIRE(c->contours.size() == 1);
    REQUIRE(c->contours[0].segments.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(c->contours[0].segments[i].start().x == cw.contours[0].segments[i].start().x);
        CHECK(c->contours[0].segments[i].start().y == cw.contours[0].segments[i].start().y);
        CHECK(c->contours[0].segments[i].end().x == cw.contours[0].segments[i].end().x);
        CHECK(c->contours[0].segments[i].end().y == cw.contours[0].segments[i].end().y);
    }
    // Pieces that do not chain: no outline.
    PreparedShape open;
    PreparedSegment piece;
    piece.p0 = {0, 0}, piece.p1 = {0.5, 0}, piece.p2 = {1, 0}, piece.fill_left = true;
    open.segments.push_back(piece);
    open.segments.push_back(piece);
    open.segments.back().p0 = {5, 5};
    CHECK_FALSE(visible_outline(open, 1e-9));
    CHECK_FALSE(visible_outline(prepare_shape(cw), 0));
    // Many pieces at one point (a fan of 100 thin triangles about the origin): past 64 starts
    // near one end the chaining gives up rather than search them all.
    auto fan = [](int n) {
        Shape f;
        for (int k = 0; k < n; ++k) {
            const double a = 2 * M_PI * k / n, b = a + 0.01;
            add_polygon(f, {{std::cos(a), std::sin(a)}, {std::cos(b), std::sin(b)}, {0, 0}});
        }
        return f;
    };
    CHECK(visible_outline(prepare_shape(fan(20)), 1e-9));
    CHECK_FALSE(visible_outline(prepare_shape(fan(100)), 1e-9));
}

// The multi-channel twin (sdf/msdf_reference.hpp) on hand-computed cases: a square's channels
// are its edges' pseudo-distances, its corners reconstruct sharp from texels where one channel
// rounds them, and the median's sign is the true inside/outside.
#include "noc/geometry/edge_colouring.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/geometry/visible_outline.hpp"
#include "noc/sdf/msdf_reference.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <optional>

using namespace noc;

namespace {

struct Coloured {
    PreparedShape shape;
    std::vector<std::uint32_t> channels;
};

Coloured coloured(const Shape& s, bool white = false) {
    ColouredShape cs = colour_edges(s);
    if (white)
        for (auto& c : cs.colour)
            c = kEdgeWhite;
    Coloured out;
    out.shape = prepare_shape(cs.shape);
    out.channels = segment_channels(out.shape, cs.colour);
    return out;
}

Shape square(double x0, double y0, double x1, double y1) {
    Shape s;
    add_polygon(s, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
    return s;
}

double med(const std::array<double, 4>& v) {
    return median3(v[0], v[1], v[2]);
}

// Bilinear of a field sampled at texel centres (i + 0.5, j + 0.5) of an n×n grid, y up.
double bilinear(const std::vector<double>& f, int n, Vec2 p) {
    double fx = std::clamp(p.x - 0.5, 0.0, n - 1.0), fy = std::clamp(p.y - 0.5, 0.0, n - 1.0);
    int x0 = std::min(int(fx), n - 2), y0 = std::min(int(fy), n - 2);
    double tx = fx - x0, ty = fy - y0;
    auto at = [&](int x, int y) { return f[std::size_t(y) * n + x]; };
    return (at(x0, y0) * (1 - tx) + at(x0 + 1, y0) * tx) * (1 - ty) +
           (at(x0, y0 + 1) * (1 - tx) + at(x0 + 1, y0 + 1) * tx) * ty;
}

} // namespace

TEST_CASE("a square's channels are its edges' pseudo-distances", "[sdf][msdf]") {
    Coloured c = coloured(square(2, 2, 8, 8));
    // Beyond the corner (8, 8): each of the corner's edges extended gives -1 (the lines x = 8
    // and y = 8), the true distance is -sqrt(2); the median is -1, as for the sharp corner.
    auto v = msdf_reference(c.shape, c.channels, {9, 9});
    CHECK(v[3] == Approx(-std::sqrt(2.0)));
    CHECK(med(v) == Approx(-1));
    // Inside near the corner: 0.5 from the right edge, 1 from the top edge.
    v = msdf_reference(c.shape, c.channels, {7.5, 7});
    CHECK(v[3] == Approx(0.5));
    CHECK(med(v) == Approx(0.5));
    // Far from corners every channel of the nearest edge's colour holds the distance.
    v = msdf_reference(c.shape, c.channels, {5, 1});
    CHECK(v[3] == Approx(-1));
    CHECK(med(v) == Approx(-1));
    // Clockwise contours measure the same (the filled side is what counts, not orientation).
    Shape cw;
    add_polygon(cw, {{2, 2}, {2, 8}, {8, 8}, {8, 2}});
    Coloured d = coloured(cw);
    auto w = msdf_reference(d.shape, d.channels, {9, 9});
    CHECK(med(w) == Approx(-1));
    CHECK(w[3] == Approx(-std::sqrt(2.0)));
}

TEST_CASE("a square's corners reconstruct sharp from msdf texels, not from one channel",
          "[sdf][msdf]") {
    // Texels 1 pixel apart over a 12-pixel grid; the square's corners fall between texels.
    const int n = 12;
    Coloured c = coloured(square(2.3, 2.3, 9.7, 9.7));
    std::vector<double> r(n * n), g(n * n), b(n * n), a(n * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            auto v = msdf_reference(c.shape, c.channels, {x + 0.5, y + 0.5});
            const std::size_t i = std::size_t(y) * n + x;
            r[i] = v[0], g[i] = v[1], b[i] = v[2], a[i] = v[3];
        }
    // Reconstructed on a 1/32-pixel grid around the corner (9.7, 9.7): the median's sign is
    // the square's, to within 0.02 pixels of its edges; the true SDF's is wrong within about
    // 0.1 pixels of the corner (its zero line cuts the corner round).
    int msdf_wrong = 0, sdf_wrong = 0, tested = 0;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            Vec2 p{8.7 + i / 32.0, 8.7 + j / 32.0};
            const bool inside = p.x < 9.7 && p.y < 9.7;
            const double edge = std::min(std::fabs(p.x - 9.7), std::fabs(p.y - 9.7));
            if (edge < 0.02) continue;
            ++tested;
            const double m = median3(bilinear(r, n, p), bilinear(g, n, p), bilinear(b, n, p));
            msdf_wrong += (m > 0) != inside;
            sdf_wrong += (bilinear(a, n, p) > 0) != inside;
        }
    CHECK(tested > 3600);
    CHECK(msdf_wrong == 0);
    CHECK(sdf_wrong > 8);
}

// Signs wrong of the median reconstructed from texels (1 pixel apart, bilinear) on a 1/32-pixel
// grid over [x0, x0 + 2]², more than 0.02 pixels from the outline.
int wrong_near(const Coloured& c, double x0, double y0) {
    const int n = 14;
    std::vector<double> r(n * n), g(n * n), b(n * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            auto v = msdf_reference(c.shape, c.channels, {x + 0.5, y + 0.5});
            const std::size_t i = std::size_t(y) * n + x;
            r[i] = v[0], g[i] = v[1], b[i] = v[2];
        }
    int wrong = 0;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            Vec2 p{x0 + i / 32.0, y0 + j / 32.0};
            const double d = signed_distance(c.shape, p);
            if (std::fabs(d) < 0.02) continue;
            wrong +=
                (median3(bilinear(r, n, p), bilinear(g, n, p), bilinear(b, n, p)) > 0) != (d > 0);
        }
    return wrong;
}

TEST_CASE("overlapping contours: coloured as the visible outline, their crossings stay sharp",
          "[sdf][msdf]") {
    // A plus sign of two overlapping bars; its four inner corners are where the bars cross.
    // Coloured bar by bar, the horizontal bar's top edge and the vertical bar's right edge are
    // both yellow: the inner corner (8.7, 8.7) between them separates no channel.
    Shape plus;
    add_polygon(plus, {{1.3, 5.3}, {12.7, 5.3}, {12.7, 8.7}, {1.3, 8.7}});
    add_polygon(plus, {{5.3, 12.7}, {5.3, 1.3}, {8.7, 1.3}, {8.7, 12.7}});
    const ColouredShape by_bar = colour_edges(plus);
    CHECK(by_bar.colour[2] == kEdgeYellow);
    CHECK(by_bar.colour[6] == kEdgeYellow);
    std::optional<Shape> outline = visible_outline(prepare_shape(plus), 1e-9);
    REQUIRE(outline);
    Coloured visible = coloured(*outline), source = coloured(plus);
    // Around the inner corner (8.7, 8.7).
    CHECK(wrong_near(visible, 7.7, 7.7) == 0);
    CHECK(wrong_near(source, 7.7, 7.7) > 0);
}

TEST_CASE("the median's sign is the true inside and outside", "[sdf][msdf]") {
    // An L (a concave corner), a triangle and a ring with a quadratic bowl.
    Shape l;
    add_polygon(l, {{1, 1}, {9, 1}, {9, 4}, {4, 4}, {4, 9}, {1, 9}});
    Shape tri;
    add_polygon(tri, {{1, 1}, {9, 2}, {3, 9}});
    Shape ring;
    Contour outer;
    outer.segments = {make_quadratic({1, 5}, {1, 1}, {5, 1}),
                      make_quadratic({5, 1}, {9, 1}, {9, 5}), make_line({9, 5}, {9, 9}),
                      make_line({9, 9}, {1, 9}), make_line({1, 9}, {1, 5})};
    ring.contours.push_back(outer);
    add_polygon(ring, {{3, 3}, {3, 7}, {7, 7}, {7, 3}}); // a clockwise hole
    for (const Shape* s : {&l, &tri, &ring}) {
        Coloured c = coloured(*s);
        int wrong = 0;
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 40; ++x) {
                auto v = msdf_reference(c.shape, c.channels, {x / 4.0 + 0.1, y / 4.0 + 0.1});
                if (std::fabs(v[3]) < 1e-9) continue;
                wrong += (med(v) > 0) != (v[3] > 0);
            }
        CHECK(wrong == 0);
    }
}

TEST_CASE("all-white edges give the pseudo-distance in every channel", "[sdf][msdf]") {
    Coloured c = coloured(square(2, 2, 8, 8), true);
    auto v = msdf_reference(c.shape, c.channels, {9, 10});
    // Nearest edge by true distance: the top edge (y = 8, extended: -2) beats the right one.
    CHECK(v[0] == Approx(-2));
    CHECK(v[1] == v[0]);
    CHECK(v[2] == v[0]);
    CHECK(v[3] == Approx(-std::sqrt(5.0)));
}

TEST_CASE("segment_channels needs a colour for every source edge", "[sdf][msdf]") {
    Shape s = square(0, 0, 1, 1);
    PreparedShape p = prepare_shape(s);
    CHECK_THROWS(segment_channels(p, {kEdgeRed}));
    std::vector<std::uint32_t> ch = segment_channels(p, {kEdgeRed, kEdgeRed, kEdgeRed, kEdgeBlue});
    REQUIRE(ch.size() == p.segments.size());
    for (std::size_t i = 0; i < ch.size(); ++i)
        CHECK((ch[i] & 7u) == (p.segments[i].source == 3 ? kEdgeBlue : kEdgeRed));
}

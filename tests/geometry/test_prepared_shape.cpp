// PreparedShape's measures against hand-computed values: the outline length that picks the
// model (pipeline/model choice) and the point on a quadratic.
#include "noc/geometry/prepared_shape.hpp"
#include "noc/geometry/shape_preprocess.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

// The parabola y = x^2 / 10 from (0, 0) to (10, 10) (control point (5, 0)), closed by the chord.
Shape parabola_and_chord() {
    Shape s;
    Contour c;
    c.segments = {make_quadratic({0, 0}, {5, 0}, {10, 10}), make_line({10, 10}, {0, 0})};
    s.contours.push_back(c);
    return s;
}

} // namespace

TEST_CASE("the visible length of a quadratic is its arc length", "[geometry][prepared]") {
    const PreparedShape p = prepare_shape(parabola_and_chord());
    REQUIRE(p.visible_count() == p.segments.size()); // nothing of it is hidden
    // Arc length of y = x^2/10 over [0, 10]: 10 * (sqrt(5)/2 + asinh(2)/4) = 14.78943; the
    // chord 10 * sqrt(2). Sixteen chords of the curve fall short of its arc by under 1e-3 of it
    // (the error of a polyline of n chords shrinks as 1/n^2).
    const double arc = 10 * (std::sqrt(5.0) / 2 + std::asinh(2.0) / 4);
    CHECK(p.visible_length() == Approx(arc + 10 * std::sqrt(2.0)).epsilon(1e-3));
    CHECK(p.visible_length() < arc + 10 * std::sqrt(2.0));
}

TEST_CASE("a prepared quadratic's point is the Bernstein combination", "[geometry][prepared]") {
    PreparedSegment s;
    s.p0 = {0, 0};
    s.p1 = {5, 0};
    s.p2 = {10, 10};
    s.quadratic = true;
    // B(1/2) = p0/4 + p1/2 + p2/4 = (5, 2.5); B(1/4) = 9/16 p0 + 6/16 p1 + 1/16 p2.
    const Vec2 half = prepared_point(s, 0.5), quarter = prepared_point(s, 0.25);
    CHECK(half.x == Approx(5.0));
    CHECK(half.y == Approx(2.5));
    CHECK(quarter.x == Approx(6.0 / 16 * 5 + 1.0 / 16 * 10));
    CHECK(quarter.y == Approx(1.0 / 16 * 10));
}

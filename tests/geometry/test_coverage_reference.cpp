#include "noc/geometry/coverage_reference.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <catch2/catch.hpp>

#include <numeric>

using namespace noc;

namespace {
double total(const std::vector<float>& img) {
    return std::accumulate(img.begin(), img.end(), 0.0);
}
} // namespace

TEST_CASE("coverage of a square with fractional edges", "[coverage]") {
    Shape s;
    add_polygon(s, {{16.25, 16.5}, {47.5, 16.5}, {47.5, 48}, {16.25, 48}});
    PreparedShape p = prepare_shape(s);
    std::vector<float> img = coverage_reference(p, 64, 64, 64);
    // Column 16 is 3/4 covered; row for y in [16, 17) (row 47 from the top) is 1/2 covered.
    CHECK(img[32 * 64 + 16] == Approx(0.75).margin(1e-9));
    CHECK(img[47 * 64 + 32] == Approx(0.5).margin(1e-9));
    CHECK(img[47 * 64 + 16] == Approx(0.375).margin(1e-9));
    CHECK(img[32 * 64 + 32] == 1.0f);
    CHECK(img[5 * 64 + 5] == 0.0f);
    CHECK(total(img) == Approx(31.25 * 31.5).epsilon(1e-9));
}

TEST_CASE("coverage integrates curved area", "[coverage]") {
    // A parabolic segment y = 32 + 16 (1 - ((x - 32)/16)^2) over [16, 48] and the chord:
    // area = 2/3 * base * height = 2/3 * 32 * 16.
    Shape s;
    Contour c;
    c.segments.push_back(make_line({48, 32}, {16, 32}));
    c.segments.push_back(make_quadratic({16, 32}, {32, 64}, {48, 32}));
    s.contours.push_back(c);
    PreparedShape p = prepare_shape(s);
    std::vector<float> img = coverage_reference(p, 64, 128, 128);
    CHECK(total(img) / 4.0 == Approx(2.0 / 3.0 * 32 * 16).epsilon(1e-5));
}

TEST_CASE("coverage of overlaps follows the fill rule", "[coverage][overlap]") {
    Shape s;
    add_polygon(s, {{10, 10}, {40, 10}, {40, 40}, {10, 40}});
    add_polygon(s, {{25, 25}, {55, 25}, {55, 55}, {25, 55}});
    PreparedShape nz = prepare_shape(s);
    CHECK(total(coverage_reference(nz, 64, 64, 64)) == Approx(900 + 900 - 225));
    s.fill_rule = FillRule::EvenOdd;
    PreparedShape eo = prepare_shape(s);
    CHECK(total(coverage_reference(eo, 64, 64, 64)) == Approx(900 + 900 - 2 * 225));
}

TEST_CASE("coverage agrees with the SDF sign away from edges", "[coverage]") {
    Shape s;
    add_polygon(s, {{8, 8}, {56, 20}, {30, 58}});
    PreparedShape p = prepare_shape(s);
    std::vector<float> img = coverage_reference(p, 64, 64, 64);
    for (int r = 0; r < 64; ++r)
        for (int c = 0; c < 64; ++c) {
            double d = signed_distance(p, texel_centre(c, r, 64));
            if (d > 0.75) CHECK(img[r * 64 + c] == 1.0f);
            if (d < -0.75) CHECK(img[r * 64 + c] == 0.0f);
        }
}

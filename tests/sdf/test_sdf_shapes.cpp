// Synthetic shapes with known distances, through the C++ reference and the OpenCL kernel.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/sdf/sdf_reference.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace noc;

namespace {

double box_sdf(Vec2 p, double x0, double y0, double x1, double y1) {
    // positive inside
    double dx = std::max(x0 - p.x, p.x - x1), dy = std::max(y0 - p.y, p.y - y1);
    if (dx <= 0 && dy <= 0) return -std::max(dx, dy);
    double ox = std::max(dx, 0.0), oy = std::max(dy, 0.0);
    return -std::sqrt(ox * ox + oy * oy);
}

std::vector<Vec2> rect(double x0, double y0, double x1, double y1, bool ccw = true) {
    std::vector<Vec2> r = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    if (!ccw) std::reverse(r.begin(), r.end());
    return r;
}

std::vector<Vec2> random_points(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 64);
    std::vector<Vec2> p(n);
    for (Vec2& v : p)
        v = {u(rng), u(rng)};
    return p;
}

// Kernel result for one shape at `points`.
SdfSamples kernel_samples(const PreparedShape& s, const std::vector<Vec2>& points) {
    SdfSampler sampler(test::runtime());
    DeviceShapes d = sampler.upload({&s});
    return sampler.sample_points(d, points, std::vector<std::uint32_t>(points.size(), 0));
}

// Checks reference and kernel against an expected distance function.
template <typename F> void check_against(const PreparedShape& s, F expected, double tol_ref) {
    std::vector<Vec2> pts = random_points(4000, 11);
    for (int r = 0; r < 64; ++r)
        for (int c = 0; c < 64; ++c)
            pts.push_back(texel_centre(c, r, 64));
    SdfSamples k = kernel_samples(s, pts);
    double worst_ref = 0, worst_k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        double e = expected(pts[i]);
        worst_ref = test::worst_of(worst_ref, std::fabs(signed_distance(s, pts[i]) - e));
        worst_k = test::worst_of(worst_k, std::fabs(double(k.d[i]) - e));
    }
    CHECK(worst_ref <= tol_ref);
    CHECK(worst_k <= 1e-3);
}

} // namespace

TEST_CASE("a square has the exact box distance", "[sdf][shapes][portable]") {
    Shape s;
    add_polygon(s, rect(16, 16, 48, 48));
    PreparedShape p = prepare_shape(s);
    CHECK(p.visible_count() == 4);
    CHECK(signed_distance(p, {32, 32}) == Approx(16));
    CHECK(signed_distance(p, {0, 32}) == Approx(-16));
    CHECK(signed_distance(p, {8, 8}) == Approx(-std::sqrt(128.0)));
    check_against(
        p, [](Vec2 q) { return box_sdf(q, 16, 16, 48, 48); }, 1e-9);
}

TEST_CASE("two overlapping squares are one seamless region", "[sdf][shapes][overlap][portable]") {
    Shape s;
    add_polygon(s, rect(10, 10, 40, 40));
    add_polygon(s, rect(25, 25, 55, 55));
    PreparedShape p = prepare_shape(s);
    // The union polygon, drawn as one contour, is the truth.
    Shape u;
    add_polygon(u,
                {{10, 10}, {40, 10}, {40, 25}, {55, 25}, {55, 55}, {25, 55}, {25, 40}, {10, 40}});
    PreparedShape pu = prepare_shape(u);
    check_against(
        p, [&](Vec2 q) { return signed_distance(pu, q); }, 1e-9);
    // On and next to the hidden edges inside the overlap, the distance is to the outer
    // boundary (a seam would give ~0 there).
    std::vector<Vec2> seam = {{39.5, 32}, {40.0, 32}, {32, 25.0}, {25.0, 30}};
    SdfSamples k = kernel_samples(p, seam);
    for (std::size_t i = 0; i < seam.size(); ++i) {
        double e = signed_distance(pu, seam[i]);
        CHECK(e > 6.9);
        CHECK(signed_distance(p, seam[i]) == Approx(e).margin(1e-9));
        CHECK(k.d[i] == Approx(e).margin(1e-4));
    }
}

TEST_CASE("squares sharing an edge leave no seam", "[sdf][shapes][overlap][portable]") {
    Shape s;
    add_polygon(s, rect(10, 20, 32, 44));
    add_polygon(s, rect(32, 20, 54, 44));
    PreparedShape p = prepare_shape(s);
    check_against(
        p, [](Vec2 q) { return box_sdf(q, 10, 20, 54, 44); }, 1e-9);
}

TEST_CASE("a square with a square hole", "[sdf][shapes][portable]") {
    Shape s;
    add_polygon(s, rect(8, 8, 56, 56));
    add_polygon(s, rect(24, 24, 40, 40, /*ccw=*/false));
    PreparedShape p = prepare_shape(s);
    auto expected = [](Vec2 q) {
        return std::min(box_sdf(q, 8, 8, 56, 56), -box_sdf(q, 24, 24, 40, 40));
    };
    check_against(p, expected, 1e-9);
    CHECK(signed_distance(p, {32, 32}) == Approx(-8));
    CHECK(signed_distance(p, {16, 32}) == Approx(8));
}

TEST_CASE("even-odd fill makes an overlap a hole; nonzero fills it", "[sdf][shapes][portable]") {
    Shape s;
    add_polygon(s, rect(10, 10, 40, 40));
    add_polygon(s, rect(25, 25, 55, 55));
    s.fill_rule = FillRule::EvenOdd;
    PreparedShape p = prepare_shape(s);
    CHECK(signed_distance(p, {32, 32}) == Approx(-7)); // inside both: a hole
    CHECK(signed_distance(p, {15, 15}) == Approx(5));
    SdfSamples k = kernel_samples(p, {{32, 32}, {15, 15}});
    CHECK(k.d[0] == Approx(-7).margin(1e-4));
    CHECK(k.d[1] == Approx(5).margin(1e-4));
}

TEST_CASE("quadratic distances match dense sampling", "[sdf][shapes][portable]") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 64);
    for (int trial = 0; trial < 30; ++trial) {
        PreparedSegment q;
        q.p0 = {u(rng), u(rng)};
        q.p1 = {u(rng), u(rng)};
        q.p2 = {u(rng), u(rng)};
        q.quadratic = true;
        // Nearly straight curves are where a closed form is weakest.
        if (trial % 3 == 0) q.p1 = 0.5 * (q.p0 + q.p2) + Vec2{1e-4, -2e-4};
        Vec2 p{u(rng), u(rng)};
        double best = 1e300, bt = 0;
        for (int i = 0; i <= 20000; ++i) {
            Vec2 e = prepared_point(q, i / 20000.0) - p;
            double d = std::sqrt(dot(e, e));
            if (d < best) best = d, bt = i / 20000.0;
        }
        for (double h = 1e-4; h > 1e-12; h *= 0.5) // refine the sampled minimum
            for (double t : {bt - h, bt + h}) {
                if (t < 0 || t > 1) continue;
                Vec2 e = prepared_point(q, t) - p;
                double d = std::sqrt(dot(e, e));
                if (d < best) best = d, bt = t;
            }
        CHECK(segment_distance(q, p) == Approx(best).margin(1e-9));
    }
}

TEST_CASE("the mask follows the three-state band rule", "[sdf][mask][portable]") {
    Shape s;
    add_polygon(s, rect(12, 12, 52, 52));
    PreparedShape p = prepare_shape(s);
    SdfSampler sampler(test::runtime());
    SdfGrid g = sampler.sample_grids(sampler.upload({&p}), 64)[0];
    int counts[3] = {0, 0, 0};
    for (std::size_t i = 0; i < g.d.size(); ++i) {
        double d = g.d[i];
        MaskState expect =
            d <= -5 ? MaskState::Exterior : (d >= 5 ? MaskState::Interior : MaskState::Band);
        CHECK(g.mask[i] == static_cast<std::uint8_t>(expect));
        CHECK(g.sdf[i] == Approx(std::clamp(0.5 + d / 8.0, 0.0, 1.0)).margin(1e-6));
        counts[g.mask[i]]++;
    }
    CHECK(counts[0] > 0);
    CHECK(counts[1] > 0);
    CHECK(counts[2] > 0);
    // Texel (col 40, row 20) is at (40.5, 43.5): 8.5 texels from the top edge, inside.
    CHECK(g.mask[20 * 64 + 40] == static_cast<std::uint8_t>(MaskState::Interior));
    CHECK(mask_state(-5.0, 4.0) == MaskState::Exterior);
    CHECK(mask_state(-4.999, 4.0) == MaskState::Band);
    CHECK(mask_state(5.0, 4.0) == MaskState::Interior);
    // The band reaches a texel past the spread on both sides: |d| < r + 1.
    CHECK(mask_state(4.999, 4.0) == MaskState::Band);
    CHECK(mask_state(4.0, 4.0) == MaskState::Band);
    CHECK(mask_state(-4.0, 4.0) == MaskState::Band);
}

TEST_CASE("an empty shape is exterior everywhere", "[sdf][shapes][portable]") {
    PreparedShape empty;
    SdfSampler sampler(test::runtime());
    SdfGrid g = sampler.sample_grids(sampler.upload({&empty}), 16)[0];
    for (std::size_t i = 0; i < g.d.size(); ++i) {
        CHECK(std::isinf(g.d[i]));
        CHECK(g.d[i] < 0);
        CHECK(g.sdf[i] == 0.0f);
        CHECK(g.mask[i] == 0);
    }
}

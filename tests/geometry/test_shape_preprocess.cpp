// Shape preprocessing at scale: the sweep and the banded winding numbers give what the plain
// algorithm gives, and the complexity limits refuse hostile outlines quickly and clearly.
#include "support/assertions.hpp"
#include "support/workloads.hpp"

#include "noc/geometry/shape_preprocess.hpp"
#include "noc/geometry/winding.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <chrono>

#include <cmath>

using namespace noc;

TEST_CASE("visibility from banded winding numbers equals the plain winding number",
          "[geometry][preprocess]") {
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
        Shape s = workload::crossing_polygon(60, 11);
        s.fill_rule = rule;
        PreparedShape p = prepare_shape(s);
        REQUIRE(p.segments.size() > 300); // split at many crossings
        // Re-derive every piece's visibility with the full winding number over all pieces.
        std::size_t visible = 0, mismatches = 0;
        for (const PreparedSegment& seg : p.segments) {
            Vec2 m = prepared_point(seg, 0.5);
            Vec2 d = seg.quadratic ? 2.0 * (seg.p2 - seg.p0) : seg.p2 - seg.p0;
            double len = std::sqrt(dot(d, d));
            Vec2 n{-d.y / len, d.x / len};
            double eps = 1e-7 * 64;
            bool vis = is_filled(winding_number(p, m + eps * n), rule) !=
                       is_filled(winding_number(p, m - eps * n), rule);
            mismatches += vis != seg.visible;
            visible += seg.visible;
        }
        CHECK(mismatches == 0);
        CHECK(visible > 0);
        // Even-odd: every piece flips the parity; nonzero: pieces between windings 1 and 2 hide.
        if (rule == FillRule::NonZero) CHECK(visible < p.segments.size());
        if (rule == FillRule::EvenOdd) CHECK(visible == p.segments.size());
    }
}

TEST_CASE("hostile outlines are refused as too complex", "[geometry][preprocess][limits]") {
    // 1001 points cross each other some 10^5 times: refused while counting, not after.
    CHECK(test::error_kind_of([] { prepare_shape(workload::crossing_polygon(1001, 2)); }) ==
          ErrorKind::FontData);
    CHECK_THROWS_WITH(prepare_shape(workload::crossing_polygon(1001, 2)),
                      Catch::Contains("glyph too complex") && Catch::Contains("split points"));
    // 301 points stay within the limits and are prepared.
    PreparedShape p = prepare_shape(workload::crossing_polygon(301, 1));
    CHECK(p.segments.size() > 10000);
    // Each limit on its own.
    PrepareOptions tight;
    tight.max_segments = 100;
    CHECK_THROWS_WITH(prepare_shape(workload::crossing_polygon(101, 3), tight),
                      Catch::Contains("101 outline segments"));
    tight = PrepareOptions{};
    tight.max_pieces = 50;
    CHECK_THROWS_WITH(prepare_shape(workload::crossing_polygon(60, 3), tight),
                      Catch::Contains("curve pieces"));
    tight = PrepareOptions{};
    tight.max_crossings = 10;
    CHECK_THROWS_WITH(prepare_shape(workload::crossing_polygon(60, 3), tight),
                      Catch::Contains("the limit is 10"));
    // Many tall thin bars side by side: no crossings, few pieces, but every vertical edge spans
    // every horizontal band, so finding the visible outline would test each piece against all
    // of them. 4,000 bars (16,000 segments) are refused at the default limits, quickly.
    auto bars = [](int n) {
        Shape sh;
        for (int i = 0; i < n; ++i) {
            double x = i * 0.01;
            Contour c;
            c.segments = {make_line({x, 0}, {x + 0.005, 0}),
                          make_line({x + 0.005, 0}, {x + 0.005, 60}),
                          make_line({x + 0.005, 60}, {x, 60}), make_line({x, 60}, {x, 0})};
            sh.contours.push_back(c);
        }
        return sh;
    };
    auto t0 = std::chrono::steady_clock::now();
    CHECK_THROWS_WITH(prepare_shape(bars(4000)),
                      Catch::Contains("glyph too complex") && Catch::Contains("visible outline"));
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5);
    // A few hundred bars are an ordinary outline.
    CHECK(prepare_shape(bars(300)).segments.size() >= 1200);
}

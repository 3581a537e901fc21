// Shape preprocessing at scale: the sweep and the banded winding numbers give what the plain
// algorithm gives, and the complexity limits refuse hostile outlines quickly and clearly.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"
#include "support/workloads.hpp"

#include "noc/font/font_face.hpp"
#include "noc/geometry/glyph_fit.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/geometry/winding.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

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
    // of them. 4,000 bars (16,000 segments) are refused at the default limits.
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
    // Their sweep visits some 112 million pairs (every vertical edge spans every other's y
    // range), past the bound on the crossing search: refused there at the default limits.
    const PrepareOptions defaults;
    PrepareStats stats;
    CHECK_THROWS_WITH(prepare_shape(bars(4000), defaults, &stats),
                      Catch::Contains("glyph too complex") &&
                          Catch::Contains("search for crossing contours"));
    CHECK(stats.crossing_search <= defaults.max_crossing_search + 4097);
    // With the sweep let through, refused from the count of the visibility tests, before any is
    // made: the work, not the time, is what is asserted.
    PrepareOptions sweep_all = defaults;
    sweep_all.max_crossing_search = 1000000000;
    CHECK_THROWS_WITH(prepare_shape(bars(4000), sweep_all, &stats),
                      Catch::Contains("glyph too complex") && Catch::Contains("visible outline"));
    CHECK(stats.crossing_search > defaults.max_crossing_search);
    CHECK(stats.winding_tests == 0);
    // A few hundred bars are an ordinary outline.
    CHECK(prepare_shape(bars(300), defaults, &stats).segments.size() >= 1200);
    CHECK(stats.winding_tests > 0);
    CHECK(stats.winding_tests <= defaults.max_winding_tests);
}

namespace {

// n diamonds of 4 quadratics around one centre, 1 unit apart: no two cross, but every piece's
// box holds the boxes of the same quarter of every diamond inside it.
Shape nested_diamonds(int n) {
    Shape sh;
    for (int k = 1; k <= n; ++k) {
        const double r = k;
        const Vec2 e{r, 0}, north{0, r}, w{-r, 0}, s{0, -r};
        auto q = [&](Vec2 a, Vec2 b) { return make_quadratic(a, 0.45 * (a + b), b); };
        Contour c;
        c.segments = {q(e, north), q(north, w), q(w, s), q(s, e)};
        sh.contours.push_back(c);
    }
    return sh;
}

} // namespace

TEST_CASE("closely nested contours are refused while the crossing search counts its steps",
          "[geometry][preprocess][limits]") {
    const PrepareOptions defaults;
    // 3,000 nested diamonds (12,000 pieces, nothing crosses): minutes of pair searches at no
    // bound; refused in the sweep once its steps pass the limit, the limit named.
    PrepareStats stats;
    try {
        prepare_shape(nested_diamonds(3000), defaults, &stats);
        FAIL_CHECK("3,000 nested diamonds were prepared");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::FontData);
        CHECK_THAT(std::string(e.what()),
                   Catch::StartsWith("glyph too complex: ") &&
                       Catch::Contains("steps of the search for crossing contours") &&
                       Catch::EndsWith("(the limit is " +
                                       std::to_string(defaults.max_crossing_search) + ")"));
    }
    // Refused right after the step that passed the limit (one pair adds at most 4097), with
    // nothing of the visibility pass done.
    CHECK(stats.crossing_search > defaults.max_crossing_search);
    CHECK(stats.crossing_search <= defaults.max_crossing_search + 4097);
    CHECK(stats.winding_tests == 0);
    // A tighter limit refuses a smaller nest the same way; a few nested diamonds are fine.
    PrepareOptions tight;
    tight.max_crossing_search = 1000;
    CHECK_THROWS_WITH(prepare_shape(nested_diamonds(40), tight, &stats),
                      Catch::Contains("the limit is 1000"));
    CHECK(stats.crossing_search <= 1000 + 4097);
    CHECK(prepare_shape(nested_diamonds(20), defaults, &stats).segments.size() == 80);
    CHECK(stats.crossing_search <= defaults.max_crossing_search);
}

TEST_CASE("the test fonts' glyphs stay well within the crossing search bound",
          "[geometry][preprocess][limits]") {
    const PrepareOptions defaults;
    for (const std::string& file : test::dataset_fonts()) {
        FontFace font(test::font_path(file));
        std::size_t most = 0, most_glyph = 0;
        // Every glyph, prepared as prepare_glyph does (fitted to the 64x64 grid).
        for (long g = 0; g < font.glyph_count(); ++g) {
            GlyphOutline o = font.load_glyph(static_cast<std::uint32_t>(g));
            if (o.shape.contours.empty()) continue;
            PrepareStats stats;
            prepare_shape(transform_shape(o.shape, fit_glyph(o.bounds)), defaults, &stats);
            if (stats.crossing_search > most) most = stats.crossing_search, most_glyph = g;
        }
        INFO(file << ": glyph " << most_glyph << " took " << most << " search steps");
        CHECK(most > 0);
        CHECK(most * 20 < defaults.max_crossing_search);
    }
}

// CFF outlines at the charstrings' own precision: FreeType's CFF engine cuts unhinted
// coordinates to whole font units, so FontFace draws CFF and CFF2 glyphs with HarfBuzz.
// tests/support/fractional-cff.otf comes from tests/support/make_cff_font.py; the coordinates
// below are that script's (keep them in step).
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/font_face.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace noc;

namespace {

// What a charstring holds: the coordinate rounded to 1/65536.
double fixed(double v) {
    return std::round(v * 65536.0) / 65536.0;
}

struct Expected {
    SegmentKind kind;
    std::vector<Vec2> points; // start, controls, end
};

Expected line(Vec2 a, Vec2 b) {
    return {SegmentKind::Line, {a, b}};
}
Expected cubic(Vec2 a, Vec2 c1, Vec2 c2, Vec2 b) {
    return {SegmentKind::Cubic, {a, c1, c2, b}};
}

// make_cff_font.py's 'a', 'b' and 'c', one contour each.
const Vec2 A0{109.386, 0.25}, A1{480.015625, -10.5}, A2{520.7, 200.123}, A3{530.333, 400.9},
    A4{300.0078125, 610.47}, A5{95.111, 590.999}, A6{60.25, 400.4}, A7{80.875, 200.6};
const std::vector<Expected> kGlyphA = {line(A0, A1), cubic(A1, A2, A3, A4), line(A4, A5),
                                       cubic(A5, A6, A7, A0)};
const Vec2 B0{-1200.6667, -800.125}, B1{30000.3, -800.125}, B2{30000.3, 25000.777};
const std::vector<Expected> kGlyphB = {line(B0, B1), line(B1, B2), line(B2, B0)};
// A zero-length line (left out), a zero-length cubic (kept), a closing line of 0.64 units.
const Vec2 C0{200.5, 100.25}, C1{400.75, 100.25}, C2{400.75, 300.5}, C3{200.9, 100.75};
const std::vector<Expected> kGlyphC = {line(C0, C1), cubic(C1, C1, C1, C1), line(C1, C2),
                                       line(C2, C3), line(C3, C0)};

// The largest distance of an outline's points from the expected ones (the same segments in the
// same order required); float's own rounding of each coordinate also checked.
double max_error(const Shape& shape, const std::vector<Expected>& expected) {
    REQUIRE(shape.contours.size() == 1);
    const std::vector<Segment>& segments = shape.contours[0].segments;
    REQUIRE(segments.size() == expected.size());
    double worst = 0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        INFO("segment " << i);
        REQUIRE(segments[i].kind == expected[i].kind);
        for (std::size_t k = 0; k < expected[i].points.size(); ++k)
            for (int axis = 0; axis < 2; ++axis) {
                double want = fixed(axis ? expected[i].points[k].y : expected[i].points[k].x);
                double got = axis ? segments[i].p[k].y : segments[i].p[k].x;
                double error = std::fabs(got - want);
                INFO("point " << k << " axis " << axis << ": " << got << " for " << want);
                CHECK(error <= std::max(1.0, std::fabs(want)) * 0x1p-23); // one float ulp
                worst = std::max(worst, error);
            }
    }
    return worst;
}

bool identical(const Shape& a, const Shape& b) {
    if (a.contours.size() != b.contours.size() || a.fill_rule != b.fill_rule) return false;
    for (std::size_t c = 0; c < a.contours.size(); ++c) {
        const std::vector<Segment>& x = a.contours[c].segments;
        const std::vector<Segment>& y = b.contours[c].segments;
        if (x.size() != y.size()) return false;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (x[i].kind != y[i].kind) return false;
            for (int k = 0; k <= x[i].degree(); ++k)
                if (x[i].p[k].x != y[i].p[k].x || x[i].p[k].y != y[i].p[k].y) return false;
        }
    }
    return true;
}

bool same_metrics(const GlyphMetrics& a, const GlyphMetrics& b) {
    return a.advance == b.advance && a.bearing_x == b.bearing_x && a.bearing_y == b.bearing_y &&
           a.width == b.width && a.height == b.height;
}

} // namespace

TEST_CASE("CFF outlines keep the charstrings' fractional coordinates", "[font][cff]") {
    FontFace font(test::support_path("fractional-cff.otf"));
    REQUIRE(font.is_cff());
    REQUIRE(font.units_per_em() == 1000);
    double worst = 0;
    const std::vector<std::pair<char32_t, const std::vector<Expected>*>> glyphs = {
        {U'a', &kGlyphA}, {U'b', &kGlyphB}, {U'c', &kGlyphC}};
    for (const auto& [cp, expected] : glyphs) {
        INFO(codepoint_label(cp));
        GlyphOutline g = font.load_char(cp);
        CHECK(g.shape.fill_rule == FillRule::NonZero);
        test::check_closed(g.shape);
        worst = std::max(worst, max_error(g.shape, *expected));
    }
    // HarfBuzz draws in float: its rounding of 30000.3 (7.8e-4) and 25000.777 (3.5e-4) is the
    // largest; below 2048 units it stays under 5e-5.
    CHECK(worst < 1e-3);
    // The exact bounds follow the exact outline (the fractions FreeType would lose).
    GlyphOutline a = font.load_char(U'a');
    CHECK(a.bounds.y0 == fixed(-10.5));
    CHECK(std::fabs(a.bounds.y1 - fixed(610.47)) < 1e-4);
    GlyphOutline b = font.load_char(U'b');
    CHECK(std::fabs(b.bounds.x0 - fixed(-1200.6667)) < 1e-3);
    CHECK(std::fabs(b.bounds.x1 - fixed(30000.3)) < 1e-3);
}

TEST_CASE("FreeType alone cuts CFF coordinates to whole units", "[font][cff]") {
    // Why HarfBuzz draws them: the same glyph through FreeType 2.12 is off by up to a unit
    // (should a later FreeType keep the fractions, the HarfBuzz path could go).
    FontFace font(test::support_path("fractional-cff.otf"));
    Shape whole = font.load_glyph_with_freetype(font.glyph_index(U'a')).shape;
    REQUIRE(whole.contours.size() == 1);
    REQUIRE(whole.contours[0].segments.size() == kGlyphA.size());
    double worst = 0;
    for (std::size_t i = 0; i < kGlyphA.size(); ++i)
        for (std::size_t k = 0; k < kGlyphA[i].points.size(); ++k) {
            const Vec2& p = whole.contours[0].segments[i].p[k];
            worst = std::max({worst, std::fabs(p.x - fixed(kGlyphA[i].points[k].x)),
                              std::fabs(p.y - fixed(kGlyphA[i].points[k].y))});
        }
    CHECK(worst > 0.5);
    CHECK(worst < 1.0);
}

TEST_CASE("CFF degenerate segments match FreeType's conventions", "[font][cff]") {
    // FreeType's CFF engine leaves zero-length lines out and keeps zero-length curves; each
    // contour ends where it starts. 'c' ends 0.64 units from its start: the closing line is
    // kept (whole units would make it vanish, as FreeType's own outline shows).
    FontFace font(test::support_path("fractional-cff.otf"));
    GlyphOutline exact = font.load_char(U'c');
    max_error(exact.shape, kGlyphC); // the five segments, in order
    Shape whole = font.load_glyph_with_freetype(exact.glyph_index).shape;
    REQUIRE(whole.contours.size() == 1);
    const std::vector<Segment>& w = whole.contours[0].segments;
    REQUIRE(w.size() == 4);
    CHECK(w[0].kind == SegmentKind::Line);
    CHECK(w[1].kind == SegmentKind::Cubic);
    CHECK(w[2].kind == SegmentKind::Line);
    CHECK(w[3].kind == SegmentKind::Line);
}

TEST_CASE("an empty CFF glyph stays empty", "[font][cff]") {
    FontFace font(test::support_path("fractional-cff.otf"));
    GlyphOutline space = font.load_char(U' ');
    CHECK(space.shape.empty());
    CHECK_FALSE(space.bounds.valid);
    CHECK(space.metrics.advance == 250);
}

TEST_CASE("CFF metrics stay FreeType's", "[font][cff]") {
    // Advance and bearings from FreeType, as before HarfBuzz drew the outlines (FreeType
    // measures its whole-unit outline for the bearings and box).
    FontFace fractional(test::support_path("fractional-cff.otf"));
    GlyphOutline a = fractional.load_char(U'a');
    CHECK(a.metrics.advance == 600);
    CHECK(a.metrics.bearing_x == 60);
    CHECK(a.metrics.bearing_y == 610);
    CHECK(a.metrics.width == 470);
    CHECK(a.metrics.height == 621);
    CHECK(same_metrics(a.metrics, fractional.load_glyph_with_freetype(a.glyph_index).metrics));

    FontFace sans(NOC_CFF_TEST_FONT);
    GlyphOutline g = sans.load_char(U'g');
    CHECK(g.metrics.advance == 550);
    CHECK(g.metrics.bearing_x == 30);
    CHECK(g.metrics.bearing_y == 539);
    CHECK(g.metrics.width == 460);
    CHECK(g.metrics.height == 757);
    GlyphOutline e_acute = sans.load_char(U'\u00E9');
    CHECK(e_acute.metrics.advance == 533);
    CHECK(e_acute.metrics.bearing_y == 740);
}

TEST_CASE("an integer CFF font loads the same outline as FreeType's", "[font][cff]") {
    // FreeSans's charstrings hold whole units only: HarfBuzz's outline is FreeType's, point for
    // point, segment for segment.
    FontFace font(NOC_CFF_TEST_FONT);
    REQUIRE(font.is_cff());
    for (char32_t cp : {U'g', U'\u00E9', U'\u00C5', U'S', U'&', U'@', U'8', U'\u00DF'}) {
        INFO(codepoint_label(cp));
        GlyphOutline exact = font.load_char(cp);
        GlyphOutline whole = font.load_glyph_with_freetype(exact.glyph_index, cp);
        CHECK_FALSE(exact.shape.empty());
        CHECK(identical(exact.shape, whole.shape));
        CHECK(exact.bounds.x0 == whole.bounds.x0);
        CHECK(exact.bounds.y1 == whole.bounds.y1);
        CHECK(same_metrics(exact.metrics, whole.metrics));
        test::check_closed(exact.shape);
    }
    // And every other glyph of the font.
    long differing = 0;
    for (long gid = 0; gid < font.glyph_count(); ++gid) {
        auto index = static_cast<std::uint32_t>(gid);
        if (!identical(font.load_glyph(index).shape, font.load_glyph_with_freetype(index).shape))
            ++differing;
    }
    CHECK(differing == 0);
}

TEST_CASE("TrueType outlines stay FreeType's", "[font]") {
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    REQUIRE_FALSE(font.is_cff());
    // 'I': four lines in whole units.
    GlyphOutline i = font.load_char(U'I');
    REQUIRE(i.shape.contours.size() == 1);
    const std::vector<Segment>& s = i.shape.contours[0].segments;
    REQUIRE(s.size() == 4);
    const Vec2 corners[] = {{380, 1409}, {380, 0}, {189, 0}, {189, 1409}};
    for (std::size_t k = 0; k < 4; ++k) {
        CHECK(s[k].kind == SegmentKind::Line);
        CHECK(s[k].p[0].x == corners[k].x);
        CHECK(s[k].p[0].y == corners[k].y);
    }
    CHECK(i.metrics.advance == 569);
    for (char32_t cp : {U'g', U'S', U'\u00E9', U'@'}) {
        INFO(codepoint_label(cp));
        GlyphOutline g = font.load_char(cp);
        GlyphOutline f = font.load_glyph_with_freetype(g.glyph_index, cp);
        CHECK(identical(g.shape, f.shape));
        CHECK(same_metrics(g.metrics, f.metrics));
    }
}

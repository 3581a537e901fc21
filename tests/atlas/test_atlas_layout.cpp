// The atlas geometry: one em-uniform scale, boxes around the ink widened by half the range and
// the padding, packed without overlap into pages within the bounds; msdf-atlas-gen's quads.
#include "support/test_helpers.hpp"

#include "noc/atlas/atlas_layout.hpp"
#include "noc/font/font_face.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

std::vector<AtlasGlyph> font_glyphs(const std::string& file, const std::u32string& chars) {
    FontFace font(test::font_path(file));
    std::vector<AtlasGlyph> out;
    for (char32_t c : chars) {
        GlyphOutline o = font.load_char(c);
        AtlasGlyph g;
        g.codepoint = static_cast<std::uint32_t>(c);
        g.glyph_index = o.glyph_index;
        g.advance = o.metrics.advance;
        g.bounds = o.shape.contours.empty() ? Bounds{} : o.bounds;
        out.push_back(g);
    }
    return out;
}

bool overlap(const AtlasGlyph& a, const AtlasGlyph& b) {
    return a.page == b.page && a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height &&
           b.y < a.y + a.height;
}

void check_packed(const AtlasLayout& L) {
    for (std::size_t i = 0; i < L.glyphs.size(); ++i) {
        const AtlasGlyph& g = L.glyphs[i];
        if (!g.has_box()) continue;
        REQUIRE(g.page >= 0);
        REQUIRE(static_cast<std::size_t>(g.page) < L.pages.size());
        const AtlasPage& p = L.pages[static_cast<std::size_t>(g.page)];
        CHECK(g.x >= 0);
        CHECK(g.y >= 0);
        CHECK(g.x + g.width <= p.width);
        CHECK(g.y + g.height <= p.height);
        for (std::size_t j = i + 1; j < L.glyphs.size(); ++j)
            if (L.glyphs[j].has_box()) CHECK_FALSE(overlap(g, L.glyphs[j]));
    }
}

} // namespace

TEST_CASE("atlas boxes hold the ink, half the range and the padding at one scale",
          "[atlas][layout]") {
    AtlasSettings s;
    s.size = 40;
    s.pxrange = 6;
    s.padding = 2;
    AtlasLayout L = layout_atlas(font_glyphs("Arimo-Regular.ttf", U"AVgj.| "), 2048, s);
    const double k = 40.0 / 2048, grow = 3 + 2 + 0.5;
    for (const AtlasGlyph& g : L.glyphs) {
        if (g.codepoint == U' ') {
            CHECK_FALSE(g.has_box());
            continue;
        }
        REQUIRE(g.has_box());
        // Each edge is the first whole pixel past the widened ink: at most one pixel more.
        CHECK(g.left <= k * g.bounds.x0 - grow);
        CHECK(g.left > k * g.bounds.x0 - grow - 1);
        CHECK(g.bottom <= k * g.bounds.y0 - grow);
        CHECK(g.bottom > k * g.bounds.y0 - grow - 1);
        CHECK(g.left + g.width >= k * g.bounds.x1 + grow);
        CHECK(g.left + g.width < k * g.bounds.x1 + grow + 1);
        CHECK(g.bottom + g.height >= k * g.bounds.y1 + grow);
        CHECK(g.bottom + g.height < k * g.bounds.y1 + grow + 1);
        // Plane bounds (em) and atlas bounds (pixels) are the same quad at `size` px per em.
        QuadBounds p = plane_bounds_em(L, g), a = atlas_bounds_px(L, g, true);
        CHECK((p.right - p.left) * s.size == Approx(a.right - a.left));
        CHECK((p.top - p.bottom) * s.size == Approx(a.top - a.bottom));
        CHECK(a.right - a.left == g.width - 1); // through the edge pixels' centres
        QuadBounds t = atlas_bounds_px(L, g, false);
        const double H = L.pages[0].height;
        CHECK(t.top == Approx(H - a.top));
        CHECK(t.bottom == Approx(H - a.bottom));
        // The centre of the box's top-left pixel, in font units.
        Vec2 c = atlas_pixel_centre(L, g, 0, 0);
        CHECK(c.x * k == Approx(g.left + 0.5));
        CHECK(c.y * k == Approx(g.bottom + g.height - 0.5));
    }
    check_packed(L);
    // One page packed in a power-of-two square at least as large as the boxes' area, cut to
    // the boxes' extent: some box touches its right and its bottom edge.
    REQUIRE(L.pages.size() == 1);
    double area = 0;
    bool right = false, bottom = false;
    for (const AtlasGlyph& g : L.glyphs) {
        area += double(g.width) * g.height;
        right = right || (g.has_box() && g.x + g.width == L.pages[0].width);
        bottom = bottom || (g.has_box() && g.y + g.height == L.pages[0].height);
    }
    CHECK(right);
    CHECK(bottom);
    CHECK(area <= double(L.pages[0].width) * L.pages[0].height);
}

TEST_CASE("atlas boxes spill onto more pages when one is full", "[atlas][layout]") {
    AtlasSettings s;
    s.size = 48;
    s.max_page = 64;
    AtlasLayout L = layout_atlas(font_glyphs("Arimo-Regular.ttf", U"ABCDEFGHIJKLMNOP"), 2048, s);
    CHECK(L.pages.size() > 2);
    for (const AtlasPage& p : L.pages) {
        CHECK(p.width == 64);
        CHECK(p.height == 64);
    }
    check_packed(L);
}

TEST_CASE("atlas settings and oversized glyphs are refused", "[atlas][layout]") {
    std::vector<AtlasGlyph> g = font_glyphs("Arimo-Regular.ttf", U"W");
    auto refused = [&](AtlasSettings s) {
        try {
            layout_atlas(g, 2048, s);
        } catch (const Error& e) {
            return e.kind() == ErrorKind::InvalidArgument;
        }
        return false;
    };
    AtlasSettings ok;
    CHECK_NOTHROW(layout_atlas(g, 2048, ok));
    AtlasSettings s = ok;
    s.size = 2;
    CHECK(refused(s));
    s = ok, s.size = std::nan("");
    CHECK(refused(s));
    s = ok, s.pxrange = 0;
    CHECK(refused(s));
    s = ok, s.padding = -1;
    CHECK(refused(s));
    s = ok, s.padding = kMaxPadding + 1;
    CHECK(refused(s));
    s = ok, s.max_page = 16;
    CHECK(refused(s));
    s = ok, s.size = 1000, s.max_page = 512; // a 'W' wider than the page
    CHECK(refused(s));
    // 200 'W's of a million pixels each: more pixels than the atlas may hold.
    std::vector<AtlasGlyph> many(200, g[0]);
    s = ok, s.size = 1000, s.max_page = 4096;
    CHECK_THROWS_AS(layout_atlas(many, 2048, s), Error);
}

TEST_CASE("atlas distances encode as msdf-atlas-gen's sdf", "[atlas][layout]") {
    CHECK(encode_atlas_distance(0, 4) == 0.5);
    CHECK(encode_atlas_distance(1, 4) == 0.75);
    CHECK(encode_atlas_distance(-1, 4) == 0.25);
    CHECK(encode_atlas_distance(2, 4) == 1.0);
    CHECK(encode_atlas_distance(-7, 4) == 0.0);
}

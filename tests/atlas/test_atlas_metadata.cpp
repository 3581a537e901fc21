// The metadata writers against the documented units: msdf-atlas-gen JSON (em, y up or down)
// and BMFont text and JSON (integer pixels, y down from the line's top).
#include "support/test_helpers.hpp"

#include "noc/atlas/atlas_metadata.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using namespace noc;

namespace {

// An atlas of 'A' and 'V' with made-up metrics and one kerning pair (no fields needed).
Atlas small_atlas() {
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    std::vector<AtlasGlyph> glyphs;
    for (char32_t c : {U'A', U'V'}) {
        GlyphOutline o = font.load_char(c);
        AtlasGlyph g;
        g.codepoint = static_cast<std::uint32_t>(c);
        g.glyph_index = o.glyph_index;
        g.advance = o.metrics.advance;
        g.bounds = o.bounds;
        glyphs.push_back(g);
    }
    AtlasSettings s;
    s.size = 40;
    Atlas a;
    a.font_family = "Arimo";
    a.layout = layout_atlas(glyphs, 2048, s);
    a.metrics = {2048, 1854, -434, 2355, -217, 150};
    a.kerning = {{U'A', U'V', -152}};
    return a;
}

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

bool has(const std::string& text, const std::string& part) {
    INFO(part);
    return text.find(part) != std::string::npos;
}

} // namespace

TEST_CASE("BMFont text holds the boxes in integer pixels, y down", "[atlas][metadata]") {
    Atlas a = small_atlas();
    std::string fnt = bmfont_text(a, {"atlas.png"});
    const double k = 40.0 / 2048;
    const long base = std::lround(1854 * k);
    CHECK(has(fnt, "common lineHeight=" + std::to_string(std::lround(2355 * k)) +
                       " base=" + std::to_string(base)));
    CHECK(has(fnt, "page id=0 file=\"atlas.png\""));
    CHECK(has(fnt, "chars count=2"));
    for (const AtlasGlyph& g : a.layout.glyphs) {
        // The box's top-left corner: `left` pixels right of the pen, its top edge
        // (bottom + height pixels above the baseline) base - yoffset below the line's top.
        const std::string line =
            "char id=" + std::to_string(g.codepoint) + " x=" + std::to_string(g.x) +
            " y=" + std::to_string(g.y) + " width=" + std::to_string(g.width) +
            " height=" + std::to_string(g.height) + " xoffset=" + std::to_string(g.left) +
            " yoffset=" + std::to_string(base - (g.bottom + g.height)) +
            " xadvance=" + std::to_string(std::lround(g.advance * k)) + " page=0 chnl=15";
        CHECK(has(fnt, line));
    }
    CHECK(has(fnt, "kernings count=1\nkerning first=65 second=86 amount=" +
                       std::to_string(std::lround(-152 * k))));
    std::string bm = bmfont_json(a, {"atlas.png"});
    CHECK(has(bm, "\"distanceField\":{\"fieldType\":\"sdf\",\"distanceRange\":4}"));
    CHECK(has(bm, "\"yoffset\":" + std::to_string(base - (a.layout.glyphs[0].bottom +
                                                          a.layout.glyphs[0].height))));
}

TEST_CASE("msdf-atlas-gen JSON: em units, y up from the bottom or down from the top",
          "[atlas][metadata]") {
    Atlas a = small_atlas();
    const AtlasGlyph& g = a.layout.glyphs[0];
    const double H = a.layout.pages[0].height, e = 40;
    for (YOrigin y : {YOrigin::Bottom, YOrigin::Top}) {
        const bool up = y == YOrigin::Bottom;
        const double f = up ? 1 : -1;
        std::string js = msdf_atlas_json(a, y, {"atlas.png"});
        CHECK(has(js, std::string("\"yOrigin\":\"") + (up ? "bottom" : "top") + "\""));
        CHECK(has(js, "\"ascender\":" + num(f * 1854 / 2048.0)));
        CHECK(has(js, "\"descender\":" + num(f * -434 / 2048.0)));
        CHECK(has(js, "\"underlineY\":" + num(f * -217 / 2048.0)));
        CHECK(has(js, "\"lineHeight\":" + num(2355 / 2048.0)));
        CHECK(has(js, "\"advance\":" + num(g.advance / 2048)));
        // Plane bounds through the edge pixels' centres, in em about the origin.
        const double l = (g.left + 0.5) / e, r = (g.left + g.width - 0.5) / e;
        const double b = (g.bottom + 0.5) / e, t = (g.bottom + g.height - 0.5) / e;
        const std::string plane = up ? "\"left\":" + num(l) + ",\"bottom\":" + num(b) +
                                           ",\"right\":" + num(r) + ",\"top\":" + num(t)
                                     : "\"left\":" + num(l) + ",\"top\":" + num(-t) +
                                           ",\"right\":" + num(r) + ",\"bottom\":" + num(-b);
        CHECK(has(js, "\"planeBounds\":{" + plane + "}"));
        // Atlas bounds in pixels: y from the page's bottom edge, or from its top.
        const double top_row = g.y + 0.5, bottom_row = g.y + g.height - 0.5;
        const std::string atlas =
            up ? "\"left\":" + num(g.x + 0.5) + ",\"bottom\":" + num(H - bottom_row) +
                     ",\"right\":" + num(g.x + g.width - 0.5) + ",\"top\":" + num(H - top_row)
               : "\"left\":" + num(g.x + 0.5) + ",\"top\":" + num(top_row) +
                     ",\"right\":" + num(g.x + g.width - 0.5) + ",\"bottom\":" + num(bottom_row);
        CHECK(has(js, "\"atlasBounds\":{" + atlas + "}"));
        CHECK(has(js, "{\"unicode1\":65,\"unicode2\":86,\"advance\":" + num(-152 / 2048.0) + "}"));
    }
}

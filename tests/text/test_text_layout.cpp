#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/prepared_glyph.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/text/text_layout.hpp"

#include <catch2/catch.hpp>

using namespace noc;

namespace {

// A pack with the glyph table of `chars` (parameters are irrelevant to layout).
NocPack table_pack_at(const std::string& path, const std::u32string& chars) {
    FontFace font(path);
    NocPack p;
    p.font_name = font.stem();
    p.units_per_em = font.units_per_em();
    for (char32_t c : chars) {
        PreparedGlyph g = prepare_glyph(font, c);
        PackGlyph pg;
        pg.codepoint = c;
        pg.glyph_index = g.outline.glyph_index;
        pg.fit_scale = g.fit.scale;
        pg.fit_offset_x = g.fit.offset.x;
        pg.fit_offset_y = g.fit.offset.y;
        pg.advance = g.outline.metrics.advance;
        p.glyphs.push_back(pg);
    }
    return p;
}
NocPack table_pack(const std::string& file, const std::u32string& chars) {
    return table_pack_at(test::font_path(file), chars);
}

} // namespace

TEST_CASE("text is shaped with GPOS kerning", "[text]") {
    NocPack p = table_pack("Arimo-Regular.ttf", U"AVTo");
    TextStyle st;
    st.size_px = 100;
    TextLayout kerned = layout_text(test::font_path("Arimo-Regular.ttf"), 0, p, "AV", st);
    st.features = "-kern";
    TextLayout plain = layout_text(test::font_path("Arimo-Regular.ttf"), 0, p, "AV", st);
    REQUIRE(kerned.instances.size() == 2);
    REQUIRE(plain.instances.size() == 2);
    CHECK(kerned.instances[0].x == plain.instances[0].x);
    CHECK(kerned.instances[1].x < plain.instances[1].x - 1.0f); // "AV" kerns together
    CHECK(kerned.instances[1].texture == 1);
}

TEST_CASE("layout places the glyph box and skips blank glyphs", "[text]") {
    NocPack p = table_pack("Arimo-Regular.ttf", U"AV");
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    GlyphOutline a = font.load_char(U'A');
    TextStyle st;
    st.size_px = 128;
    TextLayout l = layout_text(test::font_path("Arimo-Regular.ttf"), 0, p, "A V", st, 10, 200);
    REQUIRE(l.instances.size() == 2); // the space only advances the pen
    double k = 128.0 / font.units_per_em();
    const GlyphInstance& g = l.instances[0];
    CHECK(g.x == Approx(10 + 0.5 * (a.bounds.x0 + a.bounds.x1) * k).margin(1e-3));
    CHECK(g.y == Approx(200 - 0.5 * (a.bounds.y0 + a.bounds.y1) * k).margin(1e-3));
    // The glyph's larger side spans 56 of the 64 texels of its square.
    CHECK(g.size * 56.0 / 64.0 ==
          Approx(std::max(a.bounds.width(), a.bounds.height()) * k).epsilon(1e-6));
    CHECK(l.instances[1].x > g.x + a.metrics.advance * k * 0.9);
}

TEST_CASE("a glyph the pack lacks is a clear error", "[text][errors]") {
    NocPack p = table_pack("Arimo-Regular.ttf", U"AV");
    TextStyle st;
    CHECK_THROWS_WITH(layout_text(test::font_path("Arimo-Regular.ttf"), 0, p, "AX", st),
                      Catch::Contains("has no glyph") && Catch::Contains("Arimo-Regular"));
    CHECK_THROWS_WITH(layout_text(test::font_path("Arimo-Regular.ttf"), 0, p, "AX", st),
                      Catch::Contains("bake that character"));
    // A character whose own glyph is baked, shaped to another form (small capitals here, a
    // localised or contextual form by default in some fonts): the message says so.
    NocPack garamond = table_pack("EBGaramond-Regular.ttf", U"ab");
    TextStyle smcp;
    smcp.features = "smcp";
    const std::uint32_t own = FontFace(test::font_path("EBGaramond-Regular.ttf")).glyph_index(U'a');
    CHECK_THROWS_WITH(
        layout_text(test::font_path("EBGaramond-Regular.ttf"), 0, garamond, "ab", smcp),
        Catch::Contains("the pack has its own glyph " + std::to_string(own)) &&
            Catch::Contains("substitutes this form") && Catch::Contains("--closure"));
    CHECK(layout_text(test::font_path("EBGaramond-Regular.ttf"), 0, garamond, "ab", st)
              .instances.size() == 2);
    CHECK_THROWS_AS(layout_text(test::font_path("nope.ttf"), 0, p, "A", st), Error);
    NocPack wrong = p;
    wrong.units_per_em = 1000; // not the font it was baked from
    CHECK_THROWS_AS(layout_text(test::font_path("Arimo-Regular.ttf"), 0, wrong, "A", st), Error);
}

TEST_CASE("text layout refuses bad text and the wrong font", "[text][errors]") {
    NocPack p = table_pack("Arimo-Regular.ttf", U"ab");
    TextStyle st;
    const std::string arimo = test::font_path("Arimo-Regular.ttf");
    CHECK_THROWS_WITH(layout_text(arimo, 0, p, "a\xC3\x28", st),
                      Catch::Contains("malformed UTF-8"));
    // Another font: its glyph indices or advances differ from the pack's.
    try {
        layout_text(test::font_path("CarterOne-Regular.ttf"), 0, p, "ab", st);
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::InvalidArgument);
        CHECK_THAT(e.what(), Catch::Contains("not the font the pack was baked from") ||
                                 Catch::Contains("units per em"));
    }
    // A file that is no font at all.
    CHECK(test::error_kind_of([&] {
              layout_text(std::string(NOC_FONT_DIR) + "/Arimo-OFL.txt", 0, p, "ab", st);
          }) == ErrorKind::NotAFont);
    // The right font still lays out.
    CHECK(layout_text(arimo, 0, p, "ab", st).instances.size() == 2);
}

TEST_CASE("a ligature is found in the pack by its glyph index", "[text]") {
    // Shaping "fi" with the font's ligatures gives one glyph no character maps to. The pack
    // without it names it; with it (codepoint 0, looked up by glyph index) the text lays out
    // as one instance of that glyph.
    const std::string font = test::font_path("EBGaramond-Regular.ttf");
    NocPack p = table_pack("EBGaramond-Regular.ttf", U"fi");
    TextStyle st;
    std::uint32_t ligature = 0;
    try {
        layout_text(font, 0, p, "fi", st);
        FAIL("the font ligates fi: the pack lacks the ligature glyph");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::MissingGlyph);
        std::string msg = e.what();
        std::size_t at = msg.find("glyph ");
        REQUIRE(at != std::string::npos);
        ligature = static_cast<std::uint32_t>(std::stoul(msg.substr(at + 6)));
    }
    REQUIRE(ligature != FontFace(font).glyph_index(U'f'));
    PackGlyph lig = p.glyphs[0];
    lig.codepoint = 0;
    lig.glyph_index = ligature;
    p.glyphs.push_back(lig);
    TextLayout lay = layout_text(font, 0, p, "fi", st);
    REQUIRE(lay.instances.size() == 1);
    CHECK(lay.instances[0].texture == 2);
    st.features = "-liga"; // without ligatures: f and i
    TextLayout apart = layout_text(font, 0, p, "fi", st);
    REQUIRE(apart.instances.size() == 2);
    CHECK(apart.instances[0].texture == 0);
    CHECK(apart.instances[1].texture == 1);
}

TEST_CASE("a Type 1 font is shaped through FreeType", "[text]") {
    // HarfBuzz cannot read Type 1 files: the layout takes FreeType's glyphs and advances, the
    // ones the bake took, so the pack's glyph table accepts them.
    NocPack p = table_pack_at(NOC_TYPE1_TEST_FONT, U"AVo");
    FontFace font(NOC_TYPE1_TEST_FONT);
    TextStyle st;
    st.size_px = 100;
    TextLayout l = layout_text(NOC_TYPE1_TEST_FONT, 0, p, "AVo", st);
    REQUIRE(l.instances.size() == 3);
    CHECK(l.instances[0].texture == 0);
    CHECK(l.instances[1].texture == 1);
    CHECK(l.instances[2].texture == 2);
    const double k = 100.0 / font.units_per_em();
    GlyphOutline a = font.load_char(U'A'), v = font.load_char(U'V');
    // No kerning table is read: the pen moves by A's advance exactly.
    const double centre_a = 0.5 * (a.bounds.x0 + a.bounds.x1) * k;
    const double centre_v = a.metrics.advance * k + 0.5 * (v.bounds.x0 + v.bounds.x1) * k;
    CHECK(l.instances[1].x - l.instances[0].x == Approx(centre_v - centre_a).margin(1e-3));
}

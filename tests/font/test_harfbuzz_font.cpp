#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/font_face.hpp"
#include "noc/font/font_file.hpp"
#include "noc/font/glyph_set.hpp"
#include "noc/font/harfbuzz_font.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>
#include <hb.h>

using namespace noc;

namespace {

// HarfBuzz's glyphs and advances for `chars` equal FreeType's (FontFace's), in font units.
void check_against_freetype(const std::string& path, bool through_freetype) {
    const std::vector<std::uint8_t> bytes = read_font_file(path);
    HarfBuzzFont hb(bytes, path);
    FontFace font(path);
    CHECK(hb.through_freetype() == through_freetype);
    CHECK(static_cast<int>(hb.units_per_em()) == font.units_per_em());
    for (char32_t c : std::u32string(U"AVg8&fi")) {
        INFO(path << " U+" << std::hex << static_cast<unsigned>(c));
        hb_codepoint_t gid = 0;
        REQUIRE(hb_font_get_nominal_glyph(hb.get(), c, &gid));
        GlyphOutline g = font.load_char(c);
        CHECK(gid == g.glyph_index);
        CHECK(hb_font_get_glyph_h_advance(hb.get(), gid) == Approx(g.metrics.advance).margin(0.5));
        hb_glyph_extents_t e{};
        REQUIRE(hb_font_get_glyph_extents(hb.get(), gid, &e));
        CHECK(e.x_bearing == Approx(g.bounds.x0).margin(1.0));
        CHECK(e.y_bearing == Approx(g.bounds.y1).margin(1.0));
    }
}

} // namespace

TEST_CASE("HarfBuzz reads SFNT fonts itself and Type 1 fonts through FreeType, in font units",
          "[font][text]") {
    check_against_freetype(test::font_path("Arimo-Regular.ttf"), false);
    check_against_freetype(NOC_CFF_TEST_FONT, false);
    check_against_freetype(NOC_TYPE1_TEST_FONT, true);
}

TEST_CASE("a Type 1 font's closure is its characters' glyphs", "[font][text]") {
    FontFace font(NOC_TYPE1_TEST_FONT);
    std::vector<std::uint32_t> glyphs = shaped_glyphs(font, "Af8");
    REQUIRE(glyphs.size() == 3);
    CHECK(glyphs[0] == font.glyph_index(U'A'));
    CHECK(glyphs[1] == font.glyph_index(U'f'));
    CHECK(glyphs[2] == font.glyph_index(U'8'));
    CHECK(glyphs[0] != 0);
}

TEST_CASE("HarfBuzzFont refuses what neither library reads, naming it", "[font][errors]") {
    const std::string text = std::string(NOC_FONT_DIR) + "/Arimo-OFL.txt";
    std::vector<std::uint8_t> bytes = read_font_file(text);
    CHECK(test::error_kind_of([&] { HarfBuzzFont f(bytes, text); }) == ErrorKind::NotAFont);
    CHECK_THROWS_WITH(HarfBuzzFont(bytes, text), Catch::Contains(text));
    std::vector<std::uint8_t> empty;
    CHECK(test::error_kind_of([&] { HarfBuzzFont f(empty, "x"); }) == ErrorKind::NotAFont);
    std::vector<std::uint8_t> t1 = read_font_file(NOC_TYPE1_TEST_FONT);
    CHECK(test::error_kind_of([&] { HarfBuzzFont f(t1, "t1", 1); }) == ErrorKind::FaceIndex);
    CHECK(test::error_kind_of([&] { HarfBuzzFont f(t1, "t1", -1); }) == ErrorKind::FaceIndex);
    std::vector<std::uint8_t> arimo = read_font_file(test::font_path("Arimo-Regular.ttf"));
    CHECK(test::error_kind_of([&] { HarfBuzzFont f(arimo, "a", 1); }) == ErrorKind::FaceIndex);
}

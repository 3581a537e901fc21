#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/font_face.hpp"
#include "noc/font/font_file.hpp"
#include "noc/font/glyph_set.hpp"
#include "noc/font/sha256.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace noc;

TEST_CASE("glyph sets: characters, indices, every glyph, without duplicates", "[font][glyph_set]") {
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    const std::uint32_t a = font.glyph_index(U'A'), b = font.glyph_index(U'B');
    GlyphSetSpec spec;
    spec.chars = {U'B', U'A'};
    spec.glyph_indices = {a, 3, 4};
    GlyphSet set = select_glyphs(font, spec);
    // B and A from the characters; A again by index is a duplicate; 3 and 4 take the lowest
    // code point the cmap maps to them.
    REQUIRE(set.glyphs.size() == 4);
    CHECK(set.glyphs[0].glyph_index == b);
    CHECK(set.glyphs[0].codepoint == U'B');
    CHECK(set.glyphs[1].glyph_index == a);
    CHECK(set.glyphs[1].codepoint == U'A');
    const std::vector<char32_t> cps = font.glyph_codepoints();
    REQUIRE(cps.size() == static_cast<std::size_t>(font.glyph_count()));
    for (int k = 2; k < 4; ++k) {
        const GlyphRef& g = set.glyphs[k];
        CHECK(g.glyph_index == static_cast<std::uint32_t>(k + 1));
        CHECK(g.codepoint == cps[g.glyph_index]);
        if (g.codepoint != 0) CHECK(font.glyph_index(g.codepoint) == g.glyph_index);
    }
    CHECK(cps[a] == U'A');
    CHECK(cps[0] == 0); // .notdef: no character
    CHECK(set.skipped.empty());

    // Every glyph: as many as the font has (3241 in Arimo), indices 0..n-1 in order.
    spec = {};
    spec.all_glyphs = true;
    set = select_glyphs(font, spec);
    REQUIRE(set.glyphs.size() == 3241);
    for (std::size_t i = 0; i < set.glyphs.size(); ++i)
        CHECK(set.glyphs[i].glyph_index == i);
}

TEST_CASE("glyph sets: a missing character is an error, or skipped and listed",
          "[font][glyph_set]") {
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    GlyphSetSpec spec;
    spec.chars = {U'A', 0x3041, U'B', 0x3042};
    try {
        select_glyphs(font, spec);
        FAIL_CHECK("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::MissingGlyph);
        CHECK_THAT(std::string(e.what()), Catch::Contains("Arimo-Regular.ttf") &&
                                              Catch::Contains("U+3041") &&
                                              !Catch::Contains("U+3042"));
    }
    spec.skip_missing = true;
    GlyphSet set = select_glyphs(font, spec);
    REQUIRE(set.glyphs.size() == 2);
    CHECK(set.glyphs[0].codepoint == U'A');
    CHECK(set.glyphs[1].codepoint == U'B');
    CHECK(set.skipped == std::vector<char32_t>{0x3041, 0x3042});
    // Nothing left is an error too.
    spec.chars = {0x3041};
    CHECK_THROWS_WITH(select_glyphs(font, spec), Catch::Contains("no glyph to bake"));
    // A glyph index past the font's glyphs names the font's range.
    spec = {};
    spec.glyph_indices = {3241};
    CHECK_THROWS_WITH(select_glyphs(font, spec),
                      Catch::Contains("glyph index 3241 is out of range") &&
                          Catch::Contains("0..3240"));
}

TEST_CASE("glyph sets: the closure of a text holds its ligatures", "[font][glyph_set]") {
    // EB Garamond ligates "ffi" and "fl" (glyphs f_f_i and f_l, which no character maps to:
    // U+FB03 and U+FB02 are other glyphs, uniFB03 and uniFB02).
    FontFace font(test::font_path("EBGaramond-Regular.ttf"));
    const std::vector<std::uint32_t> shaped = shaped_glyphs(font, "ffi fl");
    REQUIRE(shaped.size() == 3); // ffi, space, fl
    CHECK(shaped[1] == font.glyph_index(U' '));
    const std::vector<char32_t> cps = font.glyph_codepoints();
    for (std::uint32_t g : {shaped[0], shaped[2]}) {
        CHECK(cps[g] == 0);
        for (char32_t c : {U'f', U'i', U'l', char32_t{0xFB03}, char32_t{0xFB02}})
            CHECK(font.glyph_index(c) != g);
    }
    GlyphSetSpec spec;
    spec.closure = "ffi fl";
    spec.chars = {U'f'};
    GlyphSet set = select_glyphs(font, spec);
    REQUIRE(set.glyphs.size() == 4);
    CHECK(set.glyphs[0].codepoint == U'f');
    CHECK(set.glyphs[1].glyph_index == shaped[0]);
    CHECK(set.glyphs[1].codepoint == 0);
    CHECK(set.glyphs[2].codepoint == U' ');
    CHECK(set.glyphs[3].glyph_index == shaped[2]);
    // Shaped with the same features a renderer uses by default: without ligatures they are gone.
    CHECK(shaped_glyphs(font, "f f i") == std::vector<std::uint32_t>{font.glyph_index(U'f'),
                                                                     font.glyph_index(U' '),
                                                                     font.glyph_index(U'i')});
    CHECK_THROWS_WITH(shaped_glyphs(font, "a\xC3"), Catch::Contains("malformed UTF-8"));
    // A character the font lacks shapes to .notdef: an error naming it, or skipped.
    spec = {};
    spec.closure = "f\xE3\x81\x81"
                   "f"; // fぁf
    CHECK_THROWS_WITH(select_glyphs(font, spec),
                      Catch::Contains("no glyph for U+3041") && Catch::Contains("--closure"));
    spec.skip_missing = true;
    set = select_glyphs(font, spec);
    REQUIRE(set.glyphs.size() == 1);
    CHECK(set.glyphs[0].codepoint == U'f');
    CHECK(set.skipped == std::vector<char32_t>{0x3041});
}

TEST_CASE("a font's identity: bytes, SHA-256, names and line metrics", "[font][identity]") {
    // SHA-256 against FIPS 180-2's test vectors.
    const std::string abc = "abc";
    CHECK(sha256_hex(sha256(reinterpret_cast<const std::uint8_t*>(abc.data()), abc.size())) ==
          "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(sha256_hex(sha256(nullptr, 0)) ==
          "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");

    const std::string path = test::font_path("Arimo-Regular.ttf");
    FontFace font(path);
    CHECK(font.bytes() == read_font_file(path));
    CHECK(font.bytes().size() == 318320);
    CHECK(font.postscript_name() == "Arimo-Regular");
    CHECK(font.style() == "Regular");
    // hhea and post as fontTools reads them: ascent 1854, descent -434, line gap 67; the
    // underline at -217 (its top, post) with thickness 150, which FreeType reports as its centre.
    const FaceLineMetrics m = font.line_metrics();
    CHECK(m.ascender == 1854);
    CHECK(m.descender == -434);
    CHECK(m.line_gap == 67);
    CHECK(m.line_height == 1854 + 434 + 67);
    CHECK(m.underline_position == -217 - 75);
    CHECK(m.underline_thickness == 150);
    // The same font from its bytes in memory is the same font.
    FontFace copy(read_font_file(path), "copy");
    CHECK(copy.glyph_count() == font.glyph_count());
    CHECK(copy.load_char(U'g').shape.segment_count() == font.load_char(U'g').shape.segment_count());
    CHECK(test::error_kind_of([&] { read_font_file(test::font_path("absent.ttf")); }) ==
          ErrorKind::FileNotFound);
}

#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/font_face.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace noc;

TEST_CASE("every data-set glyph loads as closed contours with metrics", "[font]") {
    for (const std::string& f : test::dataset_fonts()) {
        FontFace font(test::font_path(f));
        CHECK(font.units_per_em() > 0);
        for (char32_t c : test::dataset_chars()) {
            INFO(f << " " << codepoint_label(c));
            GlyphOutline g = font.load_char(c);
            CHECK(g.codepoint == c);
            CHECK_FALSE(g.shape.empty());
            test::check_closed(g.shape);
            REQUIRE(g.bounds.valid);
            CHECK(g.bounds.width() > 0);
            CHECK(g.bounds.height() > 0);
            CHECK(g.metrics.advance > 0);
        }
    }
}

TEST_CASE("implied on-curve points keep their half units", "[font]") {
    // TrueType stores two consecutive off-curve points; the on-curve point between them is
    // their midpoint, often at x.5 font units. Rounding it (as FT_Outline_Decompose does)
    // would leave only whole numbers.
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    int halves = 0;
    for (char32_t c : test::dataset_chars()) {
        GlyphOutline g = font.load_char(c);
        for (const Contour& ct : g.shape.contours)
            for (const Segment& s : ct.segments) {
                CHECK(s.kind != SegmentKind::Cubic);
                for (double v : {s.start().x, s.start().y})
                    if (v != std::floor(v)) {
                        CHECK(std::fabs(v - std::floor(v) - 0.5) < 1e-12);
                        ++halves;
                    }
            }
    }
    CHECK(halves > 50);
}

TEST_CASE("a space is a valid, empty glyph", "[font]") {
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    GlyphOutline g = font.load_char(U' ');
    CHECK(g.shape.empty());
    CHECK_FALSE(g.bounds.valid);
    CHECK(g.metrics.advance > 0);
}

TEST_CASE("composite glyphs arrive flattened", "[font]") {
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    GlyphOutline e = font.load_char(U'e');
    GlyphOutline e_acute = font.load_char(U'\u00E9');
    CHECK(e_acute.shape.contours.size() > e.shape.contours.size()); // the e plus the accent
    CHECK(e_acute.bounds.y1 > e.bounds.y1 + 100);
    test::check_closed(e_acute.shape);
}

TEST_CASE("CFF (.otf) fonts give cubic segments", "[font][cff]") {
    FontFace font(NOC_CFF_TEST_FONT);
    CHECK(font.is_cff());
    GlyphOutline g = font.load_char(U'S');
    int cubics = 0;
    for (const Contour& c : g.shape.contours)
        for (const Segment& s : c.segments)
            cubics += s.kind == SegmentKind::Cubic;
    CHECK(cubics > 4);
    test::check_closed(g.shape);
}

TEST_CASE("bad font input gives distinct, clear errors", "[font][errors]") {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / "noc-font-errors";
    fs::create_directories(dir);

    CHECK(test::error_kind_of([&] { FontFace f((dir / "missing.ttf").string()); }) ==
          ErrorKind::FileNotFound);
    CHECK_THROWS_WITH(FontFace((dir / "missing.ttf").string()), Catch::Contains("missing.ttf"));

    fs::path text = dir / "not-a-font.ttf";
    std::ofstream(text) << "this is not a font, just some text that FreeType cannot parse\n";
    CHECK(test::error_kind_of([&] { FontFace f(text.string()); }) == ErrorKind::NotAFont);

    fs::path empty = dir / "empty.ttf";
    std::ofstream(empty).close();
    CHECK(test::error_kind_of([&] { FontFace f(empty.string()); }) == ErrorKind::NotAFont);

    fs::path truncated = dir / "truncated.ttf";
    {
        std::ifstream in(test::font_path("Arimo-Regular.ttf"), std::ios::binary);
        std::string head(200, '\0');
        in.read(&head[0], 200);
        std::ofstream(truncated, std::ios::binary) << head;
    }
    CHECK(test::error_kind_of([&] { FontFace f(truncated.string()); }) == ErrorKind::NotAFont);

    CHECK(test::error_kind_of([&] { FontFace f(test::font_path("Arimo-Regular.ttf"), 3); }) ==
          ErrorKind::FaceIndex);
    CHECK_THROWS_WITH(FontFace(test::font_path("Arimo-Regular.ttf"), 3),
                      Catch::Contains("face index 3") && Catch::Contains("1 face"));

    FontFace font(test::font_path("Arimo-Regular.ttf"));
    CHECK_FALSE(font.has_char(U'\u3041'));
    CHECK(test::error_kind_of([&] { font.load_char(U'\u3041'); }) == ErrorKind::MissingGlyph);
    CHECK_THROWS_WITH(font.load_char(U'\u3041'), Catch::Contains("U+3041"));
    CHECK(test::error_kind_of([&] { font.load_glyph(1u << 30); }) == ErrorKind::MissingGlyph);
}

TEST_CASE("a font in memory loads like the file", "[font]") {
    std::string path = test::font_path("DancingScript-Regular.ttf");
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    FontFace file(path), memory(bytes, "embedded.ttf");
    CHECK(memory.glyph_count() == file.glyph_count());
    CHECK(memory.units_per_em() == file.units_per_em());
    GlyphOutline a = file.load_char(U'g'), b = memory.load_char(U'g');
    CHECK(a.shape.segment_count() == b.shape.segment_count());
    CHECK(a.metrics.advance == b.metrics.advance);
    CHECK(test::error_kind_of([] { FontFace f(std::vector<std::uint8_t>{}, "none"); }) ==
          ErrorKind::NotAFont);
    // A truncated font names FreeType's error in words, not only its code.
    bytes.resize(100);
    try {
        FontFace f(bytes, "cut.ttf");
        FAIL("expected an error");
    } catch (const Error& e) {
        std::string msg = e.what();
        // FreeType's own words for its error 0x55, from its error list.
        CHECK_THAT(msg, Catch::Contains("cut.ttf") &&
                            Catch::Contains("invalid stream operation (FreeType error 0x55)"));
    }
}

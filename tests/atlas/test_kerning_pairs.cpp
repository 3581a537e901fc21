// Kerning pairs against HarfBuzz shaping the pair with the font's default features, and the
// bound on the glyphs that take part.
#include "support/shaped_advance.hpp"
#include "support/test_helpers.hpp"

#include "noc/atlas/kerning_pairs.hpp"
#include "noc/atlas/line_metrics.hpp"
#include "noc/font/font_face.hpp"
#include "noc/text/shaping_font.hpp"

#include <catch2/catch.hpp>
#include <hb.h>

using namespace noc;

namespace {

// Total advance of `text` shaped by HarfBuzz with its default features.
double shaped_advance(const std::string& font_path, const std::string& text) {
    hb_blob_t* blob = hb_blob_create_from_file(font_path.c_str());
    hb_face_t* face = hb_face_create(blob, 0);
    hb_font_t* font = hb_font_create(face);
    int upem = static_cast<int>(hb_face_get_upem(face));
    hb_font_set_scale(font, upem, upem);
    const double total = test::shaped_advance(font, text);
    hb_font_destroy(font);
    hb_face_destroy(face);
    hb_blob_destroy(blob);
    return total;
}

std::vector<KerningGlyph> glyphs_of(const FontFace& font, const std::u32string& chars) {
    std::vector<KerningGlyph> out;
    for (char32_t c : chars)
        out.push_back({static_cast<std::uint32_t>(c), font.glyph_index(c)});
    return out;
}

} // namespace

TEST_CASE("kerning pairs are HarfBuzz's GPOS adjustments", "[atlas][kerning]") {
    for (const char* file : {"Arimo-Regular.ttf", "EBGaramond-Regular.ttf"}) {
        const std::string path = test::font_path(file);
        FontFace font(path);
        std::vector<KerningPair> pairs =
            kerning_pairs(ShapingFont::from_file(path), glyphs_of(font, U"AVToa"));
        auto find = [&](char32_t a, char32_t b) -> const KerningPair* {
            for (const KerningPair& k : pairs)
                if (k.first == a && k.second == b) return &k;
            return nullptr;
        };
        const KerningPair* av = find(U'A', U'V');
        INFO(file);
        REQUIRE(av != nullptr);
        CHECK(av->advance < 0); // AV kerns tighter
        const double nominal = shaped_advance(path, "A") + shaped_advance(path, "V");
        CHECK(shaped_advance(path, "AV") == Approx(nominal + av->advance));
        // Every recorded pair changes the pair's shaped advance by exactly its amount.
        for (const KerningPair& k : pairs) {
            std::string s{static_cast<char>(k.first), static_cast<char>(k.second)};
            std::string a{static_cast<char>(k.first)}, b{static_cast<char>(k.second)};
            CHECK(shaped_advance(path, s) ==
                  Approx(shaped_advance(path, a) + shaped_advance(path, b) + k.advance));
        }
        // And a pair that HarfBuzz does not kern is not recorded.
        for (char32_t a : std::u32string(U"AVToa"))
            for (char32_t b : std::u32string(U"AVToa")) {
                std::string s{static_cast<char>(a), static_cast<char>(b)};
                std::string x{static_cast<char>(a)}, y{static_cast<char>(b)};
                double d =
                    shaped_advance(path, s) - shaped_advance(path, x) - shaped_advance(path, y);
                CHECK((d != 0) == (find(a, b) != nullptr));
            }
    }
}

TEST_CASE("kerning takes at most kMaxKerningGlyphs glyphs", "[atlas][kerning]") {
    const std::string path = test::font_path("Arimo-Regular.ttf");
    FontFace font(path);
    std::vector<KerningGlyph> g = glyphs_of(font, U"AV");
    bool truncated = true;
    kerning_pairs(ShapingFont::from_file(path), g, &truncated);
    CHECK_FALSE(truncated);
    // Glyphs without a code point take no part and do not count.
    g.push_back({0, 5});
    kerning_pairs(ShapingFont::from_file(path), g, &truncated);
    CHECK_FALSE(truncated);
    std::vector<KerningGlyph> many(kMaxKerningGlyphs + 1,
                                   KerningGlyph{U'A', font.glyph_index(U'A')});
    many[0] = {U'V', font.glyph_index(U'V')};
    std::vector<KerningPair> pairs = kerning_pairs(ShapingFont::from_file(path), many, &truncated);
    CHECK(truncated);
    CHECK(pairs.size() <= kMaxKerningGlyphs * kMaxKerningGlyphs);
}

TEST_CASE("line metrics are the font's, in font units", "[atlas][kerning]") {
    LineMetrics m = line_metrics(ShapingFont::from_file(test::font_path("Arimo-Regular.ttf")));
    CHECK(m.units_per_em == 2048);
    CHECK(m.ascender > 1000);
    CHECK(m.descender < 0);
    CHECK(m.line_height >= m.ascender - m.descender);
    CHECK(m.underline_y < 0);
    CHECK(m.underline_thickness > 0);
}

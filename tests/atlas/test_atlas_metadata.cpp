// The metadata writers against the documented units: msdf-atlas-gen JSON (em, y up or down)
// and BMFont text and JSON (integer pixels, y down from the line's top); BMFont JSON's values
// against the BMFont text of the same atlas and against the font's own tables.
#include "support/shaped_advance.hpp"
#include "support/test_helpers.hpp"

#include "noc/atlas/atlas_builder.hpp"
#include "noc/atlas/atlas_metadata.hpp"
#include "noc/font/char_set.hpp"

#include <catch2/catch.hpp>
#include <hb.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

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

namespace {

// One BMFont text file as its lines: the tag ("char", "kerning", ...) and its key=value fields.
std::vector<std::pair<std::string, std::map<std::string, std::string>>>
parse_fnt(const std::string& text) {
    std::vector<std::pair<std::string, std::map<std::string, std::string>>> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string tag, word;
        words >> tag;
        std::map<std::string, std::string> fields;
        while (words >> word) {
            const std::size_t eq = word.find('=');
            if (eq != std::string::npos) fields[word.substr(0, eq)] = word.substr(eq + 1);
        }
        lines.emplace_back(tag, fields);
    }
    return lines;
}

long long field(const std::map<std::string, std::string>& f, const std::string& key) {
    auto it = f.find(key);
    REQUIRE(it != f.end());
    return std::stoll(it->second);
}

// A big-endian 16-bit signed value of a font table, read from its bytes (no HarfBuzz metrics).
int table_int16(hb_face_t* face, hb_tag_t tag, unsigned offset) {
    hb_blob_t* blob = hb_face_reference_table(face, tag);
    unsigned n = 0;
    const char* d = hb_blob_get_data(blob, &n);
    REQUIRE(offset + 2 <= n);
    const int v =
        std::int16_t(std::uint16_t((std::uint8_t(d[offset]) << 8) | std::uint8_t(d[offset + 1])));
    hb_blob_destroy(blob);
    return v;
}

// What the font's own tables say, in font units: the advances from hmtx and the pairs' kerning
// from shaping, through HarfBuzz's plain calls; the line metrics from the bytes of hhea and OS/2.
struct FontTruth {
    hb_blob_t* blob;
    hb_face_t* face;
    hb_font_t* font;
    double upem;
    explicit FontTruth(const std::string& path) {
        blob = hb_blob_create_from_file(path.c_str());
        face = hb_face_create(blob, 0);
        font = hb_font_create(face);
        upem = hb_face_get_upem(face);
        hb_font_set_scale(font, int(upem), int(upem));
    }
    ~FontTruth() {
        hb_font_destroy(font);
        hb_face_destroy(face);
        hb_blob_destroy(blob);
    }
    double advance(std::uint32_t cp) const {
        hb_codepoint_t g = 0;
        REQUIRE(hb_font_get_nominal_glyph(font, cp, &g));
        return hb_font_get_glyph_h_advance(font, g);
    }
    double shaped(const std::string& text) const { return test::shaped_advance(font, text); }
    // OpenType: the typographic metrics of OS/2 when its fsSelection has USE_TYPO_METRICS (bit
    // 7), else hhea's ascender, descender and line gap (how HarfBuzz and browsers choose).
    void line(double& ascender, double& descender, double& gap) const {
        const hb_tag_t os2 = HB_TAG('O', 'S', '/', '2'), hhea = HB_TAG('h', 'h', 'e', 'a');
        const bool typo = (table_int16(face, os2, 62) & 0x80) != 0;
        ascender = typo ? table_int16(face, os2, 68) : table_int16(face, hhea, 4);
        descender = typo ? table_int16(face, os2, 70) : table_int16(face, hhea, 6);
        gap = typo ? table_int16(face, os2, 72) : table_int16(face, hhea, 8);
    }
};

// std::lround: BMFont's integers are the pixel values rounded half away from zero.
long long pixels(double font_units, double size, double upem) {
    return std::lround(font_units * size / upem);
}

} // namespace

TEST_CASE("BMFont JSON: xadvance, kerning, lineHeight and base are the font's, in pixels, and "
          "the BMFont text's",
          "[atlas][metadata][bmfont]") {
    for (const char* file : {"Arimo-Regular.ttf", "EBGaramond-Regular.ttf"}) {
        const std::string path = test::font_path(file);
        FontFace font(path);
        const FontTruth truth(path);
        for (double size : {32.0, 45.0}) {
            INFO(file << " at " << size << " px/em");
            AtlasOptions opt;
            opt.settings.size = size;
            const std::u32string chars = U"AVTWYaoy.";
            const Atlas a = atlas_from_font(test::runtime(), font,
                                            std::vector<char32_t>(chars.begin(), chars.end()), opt);
            const nlohmann::json bm = nlohmann::json::parse(bmfont_json(a, {"atlas.png"}));
            const auto fnt = parse_fnt(bmfont_text(a, {"atlas.png"}));
            std::map<long long, long long> fnt_advance;
            std::map<std::pair<long long, long long>, long long> fnt_kerning;
            long long fnt_line = -1, fnt_base = -1;
            for (const auto& [tag, f] : fnt) {
                if (tag == "char") fnt_advance[field(f, "id")] = field(f, "xadvance");
                if (tag == "kerning")
                    fnt_kerning[{field(f, "first"), field(f, "second")}] = field(f, "amount");
                if (tag == "common") fnt_line = field(f, "lineHeight"), fnt_base = field(f, "base");
            }
            double asc = 0, desc = 0, gap = 0;
            truth.line(asc, desc, gap);
            const long long line = bm["common"]["lineHeight"], base = bm["common"]["base"];
            CHECK(line == fnt_line);
            CHECK(base == fnt_base);
            CHECK(line == pixels(asc - desc + gap, size, truth.upem));
            CHECK(base == pixels(asc, size, truth.upem));

            REQUIRE(bm["chars"].size() == chars.size() + 1); // the space, always added
            CHECK(bm["chars"].back()["id"] == 32);
            for (const auto& ch : bm["chars"]) {
                const long long id = ch["id"], xadvance = ch["xadvance"];
                INFO("U+" << std::hex << id);
                CHECK(xadvance == fnt_advance.at(id));
                CHECK(xadvance == pixels(truth.advance(std::uint32_t(id)), size, truth.upem));
            }

            // Every pair the JSON lists is the text's, and the shaped pair's adjustment.
            CHECK(bm["kernings"].size() == fnt_kerning.size());
            bool av = false;
            for (const auto& k : bm["kernings"]) {
                const long long first = k["first"], second = k["second"], amount = k["amount"];
                INFO("pair " << first << ", " << second);
                CHECK(amount == fnt_kerning.at({first, second}));
                const std::string pair =
                    encode_utf8(char32_t(first)) + encode_utf8(char32_t(second));
                const double units = truth.shaped(pair) - truth.advance(std::uint32_t(first)) -
                                     truth.advance(std::uint32_t(second));
                CHECK(amount == pixels(units, size, truth.upem));
                av = av || (first == 'A' && second == 'V');
            }
            // "AV" kerns tighter in both fonts, by more than half a pixel at these sizes.
            CHECK(av);
        }
    }
}

// pipeline/pack_font.hpp: which font a pack's text is shaped with, and the hash check.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/font_file.hpp"
#include "noc/font/sha256.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/text_renderer.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/text/text_layout.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace noc;
namespace fs = std::filesystem;

namespace {

// A pack of `chars` of a bundled font, as bake() records its font (no models: layout only).
NocPack font_pack(const std::string& file, const std::vector<char32_t>& chars, bool embed) {
    FontFace font(test::font_path(file));
    NocPack p;
    p.font_name = font.stem();
    p.font_family = font.family();
    p.units_per_em = font.units_per_em();
    p.has_font_identity = true;
    p.font = pack_font_identity(font);
    if (embed) p.font_file = font.bytes();
    for (const PreparedGlyph& g : prepare_glyphs(font, chars))
        p.glyphs.push_back(pack_glyph(g));
    return p;
}

void check_same_layout(const TextLayout& a, const TextLayout& b) {
    REQUIRE(a.instances.size() == b.instances.size());
    for (std::size_t i = 0; i < a.instances.size(); ++i) {
        CHECK(a.instances[i].texture == b.instances[i].texture);
        CHECK(a.instances[i].x == b.instances[i].x);
        CHECK(a.instances[i].y == b.instances[i].y);
        CHECK(a.instances[i].size == b.instances[i].size);
    }
    CHECK(a.advance == b.advance);
}

} // namespace

TEST_CASE("a pack records its font's identity", "[pipeline][pack_font]") {
    const std::string path = test::font_path("Arimo-Regular.ttf");
    NocPack p = font_pack("Arimo-Regular.ttf", {U'A'}, true);
    const std::vector<std::uint8_t> bytes = read_font_file(path);
    const Sha256 digest = sha256(bytes.data(), bytes.size());
    CHECK(std::equal(digest.begin(), digest.end(), p.font.sha256.begin()));
    CHECK(p.font.file_size == bytes.size());
    CHECK(p.font_file == bytes);
    CHECK(p.font.postscript_name == "Arimo-Regular");
    CHECK(p.font.style == "Regular");
    CHECK(p.font.face_index == 0);
    CHECK(p.font.line_height == 2355);
}

TEST_CASE("the embedded font shapes as the font file does", "[pipeline][pack_font]") {
    fs::path d = test::scratch_dir("pack-font-embedded");
    NocPack p = font_pack("Arimo-Regular.ttf", {U'A', U'V', U'a'}, true);
    const std::string pack_path = (d / "p.nocpack").string(); // nothing beside it
    CHECK(find_pack_font(p, pack_path).empty());              // "": the embedded font
    ShapingFont embedded = open_pack_font(p, pack_path, "");
    CHECK_THAT(embedded.label(), Catch::Contains("p.nocpack (embedded font)"));
    TextStyle st;
    st.size_px = 50;
    check_same_layout(layout_text(embedded, p, "AVa A", st),
                      layout_text(test::font_path("Arimo-Regular.ttf"), 0, p, "AVa A", st));
    // --font with the same file is used instead, and verified.
    const std::string arimo = test::font_path("Arimo-Regular.ttf");
    CHECK(find_pack_font(p, pack_path, arimo) == arimo);
    CHECK(open_pack_font(p, pack_path, arimo).label() == arimo);
}

TEST_CASE("a font with another hash is refused, naming both files", "[pipeline][pack_font]") {
    fs::path d = test::scratch_dir("pack-font-other");
    NocPack p = font_pack("Arimo-Regular.ttf", {U'A'}, false);
    const std::string pack_path = (d / "arimo.nocpack").string();
    // Another font under the pack's font name, beside the pack: found, then refused.
    fs::copy_file(test::font_path("CarterOne-Regular.ttf"), d / "Arimo-Regular.ttf");
    const std::string beside = find_pack_font(p, pack_path);
    CHECK(beside == (d / "Arimo-Regular.ttf").string());
    try {
        open_pack_font(p, pack_path, beside);
        FAIL_CHECK("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::InvalidArgument);
        CHECK_THAT(std::string(e.what()),
                   Catch::StartsWith(beside + ": not the font the pack was baked from") &&
                       Catch::Contains(pack_path) && Catch::Contains("SHA-256"));
    }
    // A copy of the right font is accepted whatever its name.
    fs::copy_file(test::font_path("Arimo-Regular.ttf"), d / "renamed.ttf");
    CHECK_NOTHROW(open_pack_font(p, pack_path, (d / "renamed.ttf").string()));
    // One byte changed is another font.
    std::vector<std::uint8_t> bytes = read_font_file(test::font_path("Arimo-Regular.ttf"));
    bytes[bytes.size() / 2] ^= 1;
    CHECK_THROWS_WITH(check_pack_font(p, pack_path, bytes, "changed.ttf"),
                      Catch::StartsWith("changed.ttf: not the font the pack was baked from"));
    // An embedded font that is not the one the identity names: the pack is corrupt, and its
    // bytes are never parsed.
    NocPack tampered = font_pack("Arimo-Regular.ttf", {U'A'}, true);
    tampered.font_file[100] ^= 1;
    try {
        open_pack_font(tampered, pack_path, "");
        FAIL_CHECK("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::PackFormat);
        CHECK_THAT(std::string(e.what()),
                   Catch::StartsWith(pack_path + " (embedded font): not the font the pack"));
    }
    // A file that is no font is reported as such first.
    CHECK(test::error_kind_of([&] {
              open_pack_font(p, pack_path, test::font_path("Arimo-OFL.txt"));
          }) == ErrorKind::NotAFont);
}

TEST_CASE("no embedded font and none beside the pack asks for --font", "[pipeline][pack_font]") {
    fs::path d = test::scratch_dir("pack-font-none");
    NocPack p = font_pack("Arimo-Regular.ttf", {U'A'}, false);
    const std::string pack_path = (d / "arimo.nocpack").string();
    try {
        find_pack_font(p, pack_path);
        FAIL_CHECK("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::FileNotFound);
        CHECK_THAT(std::string(e.what()),
                   Catch::Contains(pack_path) && Catch::Contains("--font FILE"));
    }
    // A pack of format version 1 or 2 records no hash: any font file is taken, and layout
    // checks its units per em, glyph indices and advances (text_layout.hpp).
    p.has_font_identity = false;
    fs::copy_file(test::font_path("Arimo-Regular.ttf"), d / "Arimo-Regular.ttf");
    CHECK(open_pack_font(p, pack_path, find_pack_font(p, pack_path)).label() ==
          (d / "Arimo-Regular.ttf").string());
    ShapingFont other = open_pack_font(p, pack_path, test::font_path("CarterOne-Regular.ttf"));
    CHECK_THROWS_WITH(layout_text(other, p, "A", TextStyle{}),
                      Catch::Contains("not the font the pack was baked from") ||
                          Catch::Contains("units per em"));
}

TEST_CASE("a ligature without a code point is laid out by its glyph index",
          "[pipeline][pack_font]") {
    // What `noc bake --closure "ffi"` bakes: f, i and the ffi ligature (kNoCodepoint).
    FontFace font(test::font_path("EBGaramond-Regular.ttf"));
    NocPack p = font_pack("EBGaramond-Regular.ttf", {U'f', U'i'}, true);
    GlyphSetSpec spec;
    spec.closure = "ffi";
    GlyphSet set = select_glyphs(font, spec);
    REQUIRE(set.glyphs.size() == 1);
    for (const PreparedGlyph& g : prepare_glyphs(font, set.glyphs))
        p.glyphs.push_back(pack_glyph(g));
    REQUIRE(p.glyphs[2].codepoint == kNoCodepoint);
    ShapingFont shaping = open_pack_font(p, "g.nocpack", "");
    TextStyle st;
    TextLayout lay = layout_text(shaping, p, "ffi", st);
    REQUIRE(lay.instances.size() == 1);
    CHECK(lay.instances[0].texture == 2);
    st.features = "-liga";
    TextLayout apart = layout_text(shaping, p, "ffi", st);
    REQUIRE(apart.instances.size() == 3);
    CHECK(apart.instances[0].texture == 0);
    CHECK(apart.instances[2].texture == 1);
}

TEST_CASE("packs of one font name but different font files do not render together",
          "[pipeline][pack_font]") {
    NocPack a = font_pack("Arimo-Regular.ttf", {U'A'}, false);
    NocPack b = a;
    b.font.sha256[0] ^= 1;
    CHECK_THROWS_WITH(TextRenderer(test::runtime(), {a, b}, test::font_path("Arimo-Regular.ttf")),
                      Catch::Contains("different font files"));
}

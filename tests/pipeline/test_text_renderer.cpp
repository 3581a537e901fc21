// noc::TextRenderer against its parts' twins: the layout placed in the frame and the scene
// reference renderer over the inferred textures; glyphs spread over several pool pages.
#include "support/assertions.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include "noc/pipeline/infer.hpp"
#include "noc/pipeline/text_renderer.hpp"
#include "noc/render/scene_reference.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

using namespace noc;

namespace {

const std::string kFont = "Arimo-Regular.ttf";

// A pack of `chars` with the font's glyph table and masks and random models.
NocPack glyph_pack(const std::u32string& chars) {
    return test::random_glyph_pack(kFont,
                                   test::prepared_glyphs(kFont, {chars.begin(), chars.end()}), 40);
}

} // namespace

TEST_CASE("text renders as its layout through the scene reference", "[pipeline][text]") {
    Runtime& rt = test::runtime();
    NocPack p = glyph_pack(U"abc");
    TextRendererOptions opt;
    opt.backend = PoolBackend::Buffer;
    TextRenderer renderer(rt, {p}, test::font_path(kFont), opt);
    TextStyle style;
    style.size_px = 40;
    style.color[0] = 1, style.color[1] = 0.8f, style.color[2] = 0.1f;
    FrameStyle frame;
    frame.padding = 5;
    frame.background[2] = 0.4f;
    Rgba8Image image = renderer.render("ab ca", style, frame);

    // The expected frame: the layout moved by the padding, drawn by the C++ twin.
    TextLayout lay = layout_text(test::font_path(kFont), 0, p, "ab ca", style);
    REQUIRE(lay.instances.size() == 4); // the space only advances
    Scene sc;
    sc.width = static_cast<int>(std::ceil(lay.x1 - lay.x0) + 10);
    sc.height = static_cast<int>(std::ceil(lay.y1 - lay.y0) + 10);
    std::copy(frame.background, frame.background + 4, sc.background);
    sc.instances = lay.instances;
    for (GlyphInstance& g : sc.instances)
        g.x += 5 - lay.x0, g.y += 5 - lay.y0;
    CHECK(image.width == sc.width);
    CHECK(image.height == sc.height);
    // The baseline origin the renderer reports is where the layout's pen started.
    CHECK(renderer.origin_x() == 5 - lay.x0);
    CHECK(renderer.origin_y() == 5 - lay.y0);
    InferredTextures tex = infer(rt, p, 0, PoolBackend::Buffer);
    std::vector<std::vector<float>> textures;
    for (std::size_t g = 0; g < tex.count; ++g)
        textures.emplace_back(tex.texture(g), tex.texture(g) + 64 * 64);
    std::vector<std::uint32_t> ref = render_scene_reference(sc, textures, 64);
    CHECK(test::max_channel_diff(image.pixels, ref) <= 1);
    // Ink of the text colour is there.
    int ink = 0;
    for (std::uint32_t px : image.pixels)
        ink += (px & 255) > 200 && ((px >> 16) & 255) < 100;
    CHECK(ink > 100);
}

TEST_CASE("a renderer draws the textures it is given", "[pipeline][text]") {
    Runtime& rt = test::runtime();
    const NocPack p = glyph_pack(U"ab");
    NocPack q = test::random_glyph_pack(kFont, test::prepared_glyphs(kFont, {U'a', U'b'}), 41);
    TextRendererOptions opt;
    opt.backend = PoolBackend::Buffer;
    TextRenderer renderer(rt, {p}, test::font_path(kFont), opt);
    TextRenderer theirs(rt, {q}, test::font_path(kFont), opt);
    InferredTextures tp = infer(rt, p, 0, PoolBackend::Buffer);
    InferredTextures tq = infer(rt, q, 0, PoolBackend::Buffer);
    CHECK(renderer.textures() == tp.texels);
    TextStyle style;
    style.size_px = 32;
    const Rgba8Image before = renderer.render("abba", style);
    renderer.set_textures(tq.texels);
    CHECK(renderer.textures() == tq.texels);
    const Rgba8Image after = renderer.render("abba", style);
    CHECK(after.pixels == theirs.render("abba", style).pixels);
    CHECK(after.pixels != before.pixels);
    std::vector<float> short_by_one = tq.texels;
    short_by_one.pop_back();
    CHECK(test::error_kind_of([&] { renderer.set_textures(short_by_one); }) ==
          ErrorKind::InvalidArgument);
    std::vector<float> nan = tq.texels;
    nan[7] = std::nanf("");
    CHECK(test::error_kind_of([&] { renderer.set_textures(nan); }) == ErrorKind::InvalidArgument);
    CHECK(renderer.textures() == tq.texels); // a refused set changes nothing
}

TEST_CASE("glyphs on several pool pages render as from one", "[pipeline][text][pool]") {
    Runtime& rt = test::runtime();
    // Ten glyphs, each on a page of its own when a page holds one slot: "zyx" samples three
    // pages in one frame, the whole text more than a frame samples (through a scratch page).
    NocPack p = glyph_pack(U"abcdefhxyz");
    TextRendererOptions one, paged;
    one.backend = paged.backend = PoolBackend::Buffer;
    paged.slots_per_page = 1;
    TextStyle style;
    style.size_px = 32;
    for (const char* text : {"zyx", "zyx hfedcba"}) {
        INFO(text);
        Rgba8Image a = TextRenderer(rt, {p}, test::font_path(kFont), one).render(text, style);
        Rgba8Image b = TextRenderer(rt, {p}, test::font_path(kFont), paged).render(text, style);
        CHECK(a.width == b.width);
        CHECK(a.pixels == b.pixels);
    }
}

TEST_CASE("text the packs cannot render is a clear error", "[pipeline][text][errors]") {
    Runtime& rt = test::runtime();
    NocPack p = glyph_pack(U"ab");
    TextRenderer renderer(rt, {p}, test::font_path(kFont));
    CHECK_THROWS_WITH(renderer.render("   "), Catch::Contains("no visible glyph"));
    try {
        renderer.render("abc");
        FAIL("expected MissingGlyph");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::MissingGlyph);
    }
    NocPack other = p;
    other.font_name = "Other-Regular";
    CHECK_THROWS_WITH(TextRenderer(rt, {p, other}, test::font_path(kFont)),
                      Catch::Contains("different fonts"));
}

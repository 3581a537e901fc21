// Style graphs compiled into the rasterizer against the C++ twin: every node, every blend mode,
// per-instance styles, and a fill-only graph against the plain path, bit for bit.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/prepared_glyph.hpp"
#include "noc/render/rasterizer.hpp"
#include "noc/render/scene_reference.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"
#include "noc/style/style_codegen.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace noc;

namespace {

// Exact SDFs of three glyphs with spread r and margin m.
std::vector<std::vector<float>> exact_textures(double spread, double margin) {
    FontFace font(test::font_path("CarterOne-Regular.ttf"));
    std::vector<PreparedGlyph> g;
    for (char32_t c : {U'R', U'g', U'8'})
        g.push_back(prepare_glyph(font, c, 64, margin));
    SdfSampler sampler(test::runtime());
    std::vector<std::vector<float>> t;
    for (const SdfGrid& grid : sampler.sample_grids(sampler.upload(test::shapes_of(g)), 64, spread))
        t.push_back(grid.sdf);
    return t;
}

const std::vector<std::vector<float>>& textures() {
    static const std::vector<std::vector<float>> out = exact_textures(4, 4);
    return out;
}

// Instances of every size class the effects meet: small, large, rotated, half transparent, and
// one past the frame's edge. Checker and image boundaries fall between pixel centres on the
// axis-aligned ones (integer positions, sizes of whole pixels).
Scene styled_scene(const std::vector<StyleGraph>& styles) {
    Scene sc;
    sc.width = 200;
    sc.height = 120;
    sc.background[0] = 0.2f, sc.background[1] = 0.3f, sc.background[2] = 0.4f;
    auto add = [&](std::uint32_t t, float x, float y, float size, float rot, float alpha) {
        GlyphInstance g;
        g.texture = t;
        g.x = x, g.y = y, g.size = size, g.rotation = rot;
        g.depth = float(sc.instances.size());
        g.color[0] = 0.9f, g.color[1] = 0.6f, g.color[2] = 0.2f, g.color[3] = alpha;
        g.em_texels = 40 + 4 * float(t);
        g.style = std::uint32_t(sc.instances.size() % styles.size());
        sc.instances.push_back(g);
    };
    add(0, 40, 40, 64, 0, 1);
    add(1, 110, 50, 96, 0.4f, 1);
    add(2, 170, 30, 32, 0, 0.7f);
    add(0, 60, 95, 24, -0.9f, 1);
    add(1, 150, 100, 48, 0, 1);
    add(2, 195, 110, 40, 0, 1); // over the edge
    sc.styles = styles;
    return sc;
}

std::vector<std::uint32_t> render(const Scene& sc, PoolBackend pb, FrameBackend fb,
                                  ShadeShape shape,
                                  const std::vector<std::vector<float>>& tex = textures(),
                                  float spread = 4) {
    TexturePool pool(test::runtime(), 64, pb);
    std::vector<PoolSlot> slots = pool.allocate(3);
    for (int i = 0; i < 3; ++i)
        pool.write(slots[i], tex[i]);
    Rasterizer r(test::runtime(), pb, fb, shape);
    r.set_scene(sc, slots);
    r.render(pool, 0.5f, spread);
    return r.read_frame();
}

// Every backend pair in the pixel shape and the span shape against the twin, within 1/255
// (8/255 where a GPU filters the image pool with its ~8 fractional bits).
void check_styles(const std::vector<StyleGraph>& styles) {
    const Scene sc = styled_scene(styles);
    const std::vector<std::uint32_t> ref = render_scene_reference(sc, textures(), 64);
    const bool gpu = test::runtime().info().is_gpu;
    for (PoolBackend pb : {PoolBackend::Buffer, PoolBackend::Image})
        for (FrameBackend fb : {FrameBackend::Buffer, FrameBackend::Image}) {
            if ((pb == PoolBackend::Image || fb == FrameBackend::Image) &&
                test::lacks(test::Need::Images, "the image pool or frame"))
                continue;
            INFO(pool_backend_name(pb)
                 << " pool, " << (fb == FrameBackend::Image ? "image" : "buffer"));
            CHECK(test::max_channel_diff(render(sc, pb, fb, ShadeShape::Pixel), ref) <=
                  (gpu && pb == PoolBackend::Image ? 8 : 1));
        }
    INFO("span shape");
    CHECK(test::max_channel_diff(
              render(sc, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Span), ref) <= 1);
}

// The buffer backends' pixel and span shapes against `ref`, from textures of spread r.
void check_both_shapes(const Scene& sc, const std::vector<std::vector<float>>& tex, float spread,
                       const std::vector<std::uint32_t>& ref) {
    for (ShadeShape shape : {ShadeShape::Pixel, ShadeShape::Span}) {
        INFO((shape == ShadeShape::Span ? "span shape" : "pixel shape"));
        CHECK(test::max_channel_diff(
                  render(sc, PoolBackend::Buffer, FrameBackend::Buffer, shape, tex, spread), ref) <=
              1);
    }
}

StyleNode node(NodeKind k) {
    StyleNode n;
    n.kind = k;
    return n;
}

StyleLength px(float v) {
    return {v, StyleUnit::Pixels};
}
StyleLength em(float v) {
    return {v, StyleUnit::Em};
}

std::vector<ColorStop> stops3() {
    std::vector<ColorStop> s(3);
    s[0] = {0.0f, {1, 0, 0, 1}};
    s[1] = {0.4f, {0, 1, 0.5f, 0.8f}};
    s[2] = {1.0f, {0, 0, 1, 1}};
    return s;
}

StyleGraph one_layer(std::vector<StyleNode> nodes, BlendMode blend = BlendMode::Over,
                     float opacity = 1) {
    StyleGraph g;
    g.name = "test";
    StyleLayer L;
    L.nodes = std::move(nodes);
    L.blend = blend;
    L.opacity = opacity;
    g.layers.push_back(L);
    return g;
}

} // namespace

TEST_CASE("style: a fill-only graph renders bit-identically to the plain path", "[style]") {
    Scene plain = styled_scene({StyleGraph{}});
    plain.styles.clear();
    Scene styled = styled_scene({one_layer({node(NodeKind::Fill)})});
    for (PoolBackend pb : {PoolBackend::Buffer, PoolBackend::Image})
        for (FrameBackend fb : {FrameBackend::Buffer, FrameBackend::Image}) {
            if ((pb == PoolBackend::Image || fb == FrameBackend::Image) &&
                test::lacks(test::Need::Images, "the image pool or frame"))
                continue;
            INFO(pool_backend_name(pb) << (fb == FrameBackend::Image ? " image" : " buffer"));
            CHECK(render(styled, pb, fb, ShadeShape::Pixel) ==
                  render(plain, pb, fb, ShadeShape::Pixel));
        }
    CHECK(render(styled, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Span) ==
          render(plain, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Span));
    // A layer with no band is the glyph's fill too.
    StyleGraph no_band = one_layer({});
    CHECK(render(styled_scene({no_band}), PoolBackend::Buffer, FrameBackend::Buffer,
                 ShadeShape::Pixel) ==
          render(plain, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Pixel));
}

TEST_CASE("style: every band matches the C++ twin", "[style]") {
    StyleNode outline = node(NodeKind::Outline);
    outline.width = px(2.5f);
    StyleNode outer = node(NodeKind::OuterGlow);
    outer.width = px(6);
    StyleNode inner = node(NodeKind::InnerGlow);
    inner.width = em(0.05f);
    StyleNode drop = node(NodeKind::DropShadow);
    drop.shift[0] = px(3), drop.shift[1] = px(2), drop.width = px(4);
    StyleNode ishadow = node(NodeKind::InnerShadow);
    ishadow.shift[0] = em(-0.03f), ishadow.shift[1] = px(1.5f), ishadow.width = px(2);
    for (const StyleNode& band : {outline, outer, inner, drop, ishadow}) {
        INFO(node_kind_name(band.kind));
        StyleNode solid = node(NodeKind::Solid);
        solid.color[0] = 0.1f, solid.color[1] = 0.8f, solid.color[2] = 0.9f, solid.color[3] = 0.9f;
        check_styles({one_layer({solid, band})});
    }
}

TEST_CASE("style: every fill source matches the C++ twin", "[style]") {
    std::vector<StyleNode> sources;
    StyleNode lin = node(NodeKind::LinearGradient);
    lin.stops = stops3();
    lin.rotation = 30;
    sources.push_back(lin);
    StyleNode rad = node(NodeKind::RadialGradient);
    rad.stops = stops3();
    rad.space = FillSpace::Screen;
    rad.scale[0] = rad.scale[1] = 1.0f / 120;
    sources.push_back(rad);
    StyleNode vn = node(NodeKind::ValueNoise);
    vn.stops = stops3();
    vn.scale[0] = 7, vn.scale[1] = 5;
    vn.seed = 12345;
    sources.push_back(vn);
    StyleNode gn = node(NodeKind::GradientNoise);
    gn.stops = stops3();
    gn.space = FillSpace::Screen;
    gn.scale[0] = gn.scale[1] = 0.07f;
    gn.offset[0] = -3.3f;
    sources.push_back(gn);
    StyleNode ch = node(NodeKind::Checker);
    ch.scale[0] = ch.scale[1] = 4; // cell edges at whole pixels on the axis-aligned instances
    ch.color2[0] = 0.2f;
    sources.push_back(ch);
    for (const StyleNode& s : sources) {
        INFO(node_kind_name(s.kind));
        check_styles({one_layer({s, node(NodeKind::Fill)})});
    }
}

TEST_CASE("style: an image fill, edge ramp and bevel match the C++ twin", "[style]") {
    StyleGraph g = one_layer({});
    StyleImage im;
    im.name = "pattern";
    im.width = 5, im.height = 3;
    for (int i = 0; i < 15; ++i)
        for (float v : {float(i % 5) / 4, float(i / 5) / 2, 0.5f, 1.0f - 0.05f * float(i)})
            im.rgba.push_back(v);
    g.images.push_back(im);
    StyleNode img = node(NodeKind::Image);
    img.image = 0;
    img.scale[0] = 2, img.scale[1] = 1.5f;
    img.rotation = 15;
    img.offset[0] = 0.1f;
    StyleNode edge = node(NodeKind::EdgeRamp);
    edge.stops = {{-1.0f, {1, 1, 1, 1}}, {0.0f, {1, 0, 1, 0.5f}}, {2.5f, {0, 0, 0, 0}}};
    StyleNode edge_em = edge;
    edge_em.width.unit = StyleUnit::Em;
    for (ColorStop& s : edge_em.stops)
        s.position *= 0.02f;
    StyleNode bevel = node(NodeKind::Bevel);
    bevel.width = px(3);
    bevel.light[0] = -0.5f, bevel.light[1] = -1, bevel.light[2] = 0.7f;
    bevel.specular = 0.8f, bevel.shininess = 12;
    g.layers[0].nodes = {img, node(NodeKind::Fill)};
    {
        INFO("image");
        check_styles({g});
    }
    for (const StyleNode& n : {edge, edge_em, bevel}) {
        INFO(node_kind_name(n.kind));
        check_styles({one_layer({node(NodeKind::Fill), n})});
    }
}

TEST_CASE("style: blend modes, layer opacity and per-instance styles match the twin",
          "[style][portable]") {
    StyleNode shadow = node(NodeKind::DropShadow);
    shadow.shift[0] = px(2), shadow.shift[1] = px(3), shadow.width = px(3);
    StyleNode dark = node(NodeKind::Solid);
    dark.color[0] = 0.05f, dark.color[1] = 0.0f, dark.color[2] = 0.1f, dark.color[3] = 0.7f;
    StyleNode glow = node(NodeKind::OuterGlow);
    glow.width = px(5);
    StyleNode cyan = node(NodeKind::Solid);
    cyan.color[0] = 0.2f, cyan.color[1] = 0.9f, cyan.color[2] = 1.0f, cyan.color[3] = 0.8f;
    StyleNode lin = node(NodeKind::LinearGradient);
    lin.stops = stops3();
    for (BlendMode mode :
         {BlendMode::Over, BlendMode::Multiply, BlendMode::Screen, BlendMode::Add}) {
        INFO(blend_mode_name(mode));
        StyleGraph g = one_layer({dark, shadow});
        g.layers.push_back(one_layer({cyan, glow}, BlendMode::Over, 0.6f).layers[0]);
        g.layers.push_back(one_layer({lin, node(NodeKind::Fill)}, mode, 0.9f).layers[0]);
        // Per-instance: the instances alternate between this graph and a plain fill.
        check_styles({g, one_layer({node(NodeKind::Fill)})});
    }
}

TEST_CASE("style: the generated code holds only the graph's nodes and builds once", "[style]") {
    StyleNode glow = node(NodeKind::OuterGlow);
    glow.width = px(4);
    const std::string fill_only = style_program_source({one_layer({node(NodeKind::Fill)})}, 4);
    const std::string glowing = style_program_source({one_layer({glow})}, 4);
    // The shading functions (past the shared helpers) call nothing the graph lacks.
    const std::string body = fill_only.substr(fill_only.find("float4 noc_style_pixel("));
    CHECK(body.find("noc_pool_sample") == std::string::npos);
    CHECK(body.find("noise") == std::string::npos);
    CHECK(glowing.find("1.0f + d /") != std::string::npos);
    // The same graphs again: the runtime's program cache has them.
    const Scene sc = styled_scene({one_layer({glow})});
    render(sc, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Pixel);
    const std::size_t built = test::runtime().programs_built();
    render(sc, PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Pixel);
    CHECK(test::runtime().programs_built() == built);
}

TEST_CASE("style: a wider SDF range and margin let bands and shadows reach further", "[style]") {
    // The same scene from textures of spread 8 in an 8-texel margin (noc bake --spread 8
    // --margin 8): a 7-texel glow and a 7-texel shadow offset draw past what spread 4 holds.
    const auto wide = exact_textures(8, 8), narrow = exact_textures(4, 8);
    StyleNode glow = node(NodeKind::OuterGlow);
    glow.width = em(0.15f);
    StyleNode shadow = node(NodeKind::DropShadow);
    shadow.shift[0] = em(0.12f), shadow.shift[1] = em(0.1f), shadow.width = px(2);
    StyleNode white = node(NodeKind::Solid);
    for (const StyleNode& n : {glow, shadow}) {
        INFO(node_kind_name(n.kind));
        Scene sc = styled_scene({one_layer({white, n})});
        sc.margin = 8;
        for (GlyphInstance& g : sc.instances)
            g.em_texels = 48; // a glyph's box is 48 texels in the 8-texel margin
        const auto ref = render_scene_reference(sc, wide, 64, 0.5f, 8);
        check_both_shapes(sc, wide, 8, ref);
        const std::uint32_t bg = ref.front();
        auto touched = [&](const std::vector<std::uint32_t>& f) {
            return std::count_if(f.begin(), f.end(), [&](std::uint32_t p) { return p != bg; });
        };
        if (n.kind == NodeKind::OuterGlow) {
            // From spread-4 SDFs of the same fit the glow stops at 3.5 texels: fewer pixels.
            const auto ref4 = render_scene_reference(sc, narrow, 64, 0.5f, 4);
            CHECK(touched(ref) > touched(ref4) + 500);
        } else {
            // Within a 4-texel margin the shadow's 5.8-texel offset is cut to 4.
            Scene cut = sc;
            cut.margin = 4;
            CHECK(test::max_channel_diff(render_scene_reference(cut, wide, 64, 0.5f, 8), ref) >
                  100);
        }
    }
}

TEST_CASE("the fixed effects reach what an SDF of spread 8 holds too", "[style][effects]") {
    const auto wide = exact_textures(8, 8);
    Scene sc = styled_scene({StyleGraph{}});
    sc.styles.clear();
    sc.effects.glow_radius = 30; // clamped to 7.5 texels, not 3.5
    sc.effects.outline_width = 12;
    sc.effects.shadow_color[3] = 0.6f;
    sc.effects.shadow_offset[0] = 3, sc.effects.shadow_offset[1] = 2;
    sc.effects.shadow_softness = 6;
    const auto ref = render_scene_reference(sc, wide, 64, 0.5f, 8);
    check_both_shapes(sc, wide, 8, ref);
    CHECK(test::max_channel_diff(render_scene_reference(sc, wide, 64, 0.5f, 4), ref) > 50);
}

TEST_CASE("style: scenes with bad styles are refused before any frame", "[style]") {
    StyleGraph g = one_layer({node(NodeKind::Fill)});
    Scene sc = styled_scene({g});
    sc.instances[2].style = 3;
    TexturePool pool(test::runtime(), 64, PoolBackend::Buffer);
    std::vector<PoolSlot> slots = pool.allocate(3);
    Rasterizer r(test::runtime(), PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Pixel);
    REQUIRE_THROWS_WITH(r.set_scene(sc, slots), Catch::Contains("instance 2 names style 3 of 1"));
    sc = styled_scene({g});
    sc.effects.outline_width = 2;
    REQUIRE_THROWS_WITH(r.set_scene(sc, slots), Catch::Contains("not both"));
    StyleNode bad = node(NodeKind::Outline);
    bad.width = px(-1);
    sc = styled_scene({one_layer({node(NodeKind::Fill), bad})});
    REQUIRE_THROWS_WITH(r.set_scene(sc, slots), Catch::Contains("layer 1, node 2 (outline)"));
}

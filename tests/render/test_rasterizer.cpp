// The tiled rasterizer against its C++ twin, depth order and blending, edges and extremes.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/prepared_glyph.hpp"
#include "noc/render/rasterizer.hpp"
#include "noc/render/scene_reference.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"
#include "support/workloads.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace noc;

namespace {

std::vector<std::vector<float>> glyph_textures() {
    FontFace font(test::font_path("CarterOne-Regular.ttf"));
    std::vector<PreparedGlyph> g;
    for (char32_t c : {U'A', U'g', U'8', U'O'})
        g.push_back(prepare_glyph(font, c));
    std::vector<const PreparedShape*> shapes;
    for (const PreparedGlyph& x : g)
        shapes.push_back(&x.shape);
    SdfSampler sampler(test::runtime());
    std::vector<std::vector<float>> out;
    for (const SdfGrid& grid : sampler.sample_grids(sampler.upload(shapes), 64))
        out.push_back(grid.sdf);
    return out;
}

struct Setup {
    TexturePool pool;
    std::vector<PoolSlot> slots;
    Setup(PoolBackend b, const std::vector<std::vector<float>>& tex,
          std::uint32_t slots_per_page = 0)
        : pool(test::runtime(), 64, b, slots_per_page) {
        slots = pool.allocate(static_cast<std::uint32_t>(tex.size()));
        for (std::size_t i = 0; i < tex.size(); ++i)
            pool.write(slots[i], tex[i]);
    }
};

std::vector<std::uint32_t> render(const Scene& sc, PoolBackend pb, FrameBackend fb,
                                  const std::vector<std::vector<float>>& tex,
                                  ShadeShape shape = ShadeShape::Pixel) {
    Setup s(pb, tex);
    Rasterizer r(test::runtime(), pb, fb, shape);
    r.set_scene(sc, s.slots);
    r.render(s.pool);
    return r.read_frame();
}

using Backends = std::vector<std::pair<PoolBackend, FrameBackend>>;

// Renders sc with each (pool, frame) pair of the pixel shape and with the CPU span shape, and
// checks each frame against ref within 1/255 (8/255 for a GPU's image sampling when
// gpu_image_tolerance: ~8 fractional bits of hardware filtering).
void check_against(const Scene& sc, const std::vector<std::vector<float>>& tex,
                   const std::vector<std::uint32_t>& ref, const Backends& backends,
                   bool gpu_image_tolerance) {
    for (const auto& [pb, fb] : backends) {
        if ((pb == PoolBackend::Image || fb == FrameBackend::Image) &&
            test::lacks(test::Need::Images, "the image pool or frame"))
            continue;
        INFO(pool_backend_name(pb)
             << " pool, " << (fb == FrameBackend::Image ? "image" : "buffer") << " frame");
        bool wide =
            gpu_image_tolerance && test::runtime().info().is_gpu && pb == PoolBackend::Image;
        CHECK(test::max_channel_diff(render(sc, pb, fb, tex), ref) <= (wide ? 8 : 1));
    }
    // The CPU shape (16-pixel spans) computes the same pixels.
    CHECK(test::max_channel_diff(
              render(sc, PoolBackend::Buffer, FrameBackend::Buffer, tex, ShadeShape::Span), ref) <=
          1);
}

// A 240×150 scene of the 4 test textures, sizes from min_size to 90 px.
Scene small_scene(std::uint32_t instances, float min_size, std::uint64_t seed) {
    SceneSettings ss;
    ss.instances = instances;
    ss.width = 240;
    ss.height = 150;
    ss.min_size = min_size;
    ss.max_size = 90;
    ss.seed = seed;
    return generate_scene(ss, 4);
}

} // namespace

TEST_CASE("a small scene matches the C++ reference renderer", "[raster][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Scene sc = small_scene(40, 12, 5);
    sc.background[0] = 0.1f, sc.background[1] = 0.2f, sc.background[2] = 0.3f;
    for (std::size_t i = 0; i < sc.instances.size(); i += 3)
        sc.instances[i].color[3] = 0.6f;
    std::vector<std::uint32_t> ref = render_scene_reference(sc, tex, 64);
    check_against(sc, tex, ref,
                  {{PoolBackend::Buffer, FrameBackend::Buffer},
                   {PoolBackend::Buffer, FrameBackend::Image},
                   {PoolBackend::Image, FrameBackend::Buffer},
                   {PoolBackend::Image, FrameBackend::Image}},
                  true);
}

TEST_CASE("a scene over several pool pages matches the reference", "[raster][pages][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Scene sc = small_scene(40, 12, 11);
    sc.effects.outline_width = 1.5f; // the effects' second sample reads the same pages
    std::vector<std::uint32_t> ref = render_scene_reference(sc, tex, 64);
    for (PoolBackend pb : {PoolBackend::Buffer, PoolBackend::Image}) {
        if (pb == PoolBackend::Image && test::lacks(test::Need::Images, "the image pool")) continue;
        INFO(pool_backend_name(pb));
        // One slot a page: the four textures sit on four pages, allocated out of order.
        Setup s(pb, {}, 1);
        std::vector<PoolSlot> slots(4);
        for (int i : {2, 0, 3, 1})
            slots[i] = s.pool.allocate(1)[0];
        for (int i = 0; i < 4; ++i)
            s.pool.write(slots[i], tex[i]);
        REQUIRE(s.pool.pages() == 4);
        bool wide = test::runtime().info().is_gpu && pb == PoolBackend::Image;
        for (FrameBackend fb : {FrameBackend::Buffer, FrameBackend::Image}) {
            Rasterizer r(test::runtime(), pb, fb, ShadeShape::Pixel);
            r.set_scene(sc, slots);
            r.render(s.pool);
            CHECK(test::max_channel_diff(r.read_frame(), ref) <= (wide ? 8 : 1));
        }
        if (pb == PoolBackend::Buffer) {
            Rasterizer r(test::runtime(), pb, FrameBackend::Buffer, ShadeShape::Span);
            r.set_scene(sc, slots);
            r.render(s.pool);
            CHECK(test::max_channel_diff(r.read_frame(), ref) <= 1);
        }
    }
}

TEST_CASE("a scene on more pool pages than a frame samples is refused", "[raster][pages]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    TexturePool pool(test::runtime(), 64, PoolBackend::Buffer, 1);
    std::vector<PoolSlot> slots = pool.allocate(kFramePages + 1);
    Scene sc = small_scene(40, 12, 3);
    for (std::size_t i = 0; i < sc.instances.size(); ++i)
        sc.instances[i].texture = static_cast<std::uint32_t>(i % slots.size());
    Rasterizer r(test::runtime(), PoolBackend::Buffer, FrameBackend::Buffer);
    CHECK_THROWS_WITH(r.set_scene(sc, slots), Catch::Contains("more than 8 texture pool pages"));
    sc.instances.resize(kFramePages); // textures 0..7: eight pages are fine
    r.set_scene(sc, slots);
    r.render(pool);
}

TEST_CASE("procedural effects match the C++ reference renderer", "[raster][effects][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Scene sc = small_scene(30, 20, 8);
    EffectStyle& fx = sc.effects;
    // In pixels; the smaller instances (0.3 px per texel) hit the per-texture clamps.
    fx.outline_width = 2;
    fx.outline_color[0] = 1, fx.outline_color[1] = 0.5f, fx.outline_color[2] = 0;
    fx.glow_radius = 4;
    fx.glow_color[3] = 0.7f;
    fx.shadow_offset[0] = 3, fx.shadow_offset[1] = -2;
    fx.shadow_softness = 1.5f;
    fx.shadow_color[3] = 0.6f;
    std::vector<std::uint32_t> ref = render_scene_reference(sc, tex, 64);
    Scene plain = sc;
    plain.effects = {};
    CHECK(ref != render_scene_reference(plain, tex, 64)); // the effects show
    check_against(
        sc, tex, ref,
        {{PoolBackend::Buffer, FrameBackend::Buffer}, {PoolBackend::Image, FrameBackend::Buffer}},
        true);
}

TEST_CASE("each effect lands where its definition puts it", "[raster][effects][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Scene sc;
    sc.width = sc.height = 128;
    GlyphInstance g;
    g.texture = 3; // 'O' of Carter One
    g.x = g.y = 64;
    g.size = 128; // 2 px per texel
    sc.instances = {g};
    auto red = [](std::uint32_t px) { return int(px & 255); };
    auto green = [](std::uint32_t px) { return int((px >> 8) & 255); };
    std::vector<std::uint32_t> plain = render_scene_reference(sc, tex, 64);
    // Scan the middle row from the left edge to the first pixel of the fill.
    const int row = 64 * 128;
    int edge = 0;
    while (edge < 64 && red(plain[row + edge]) < 128)
        ++edge;
    REQUIRE(edge > 8);
    REQUIRE(edge < 40);
    // Outline of 4 px (2 texels) in green: green just outside the fill, black farther out.
    sc.effects.outline_width = 4;
    sc.effects.outline_color[1] = 1;
    std::vector<std::uint32_t> o = render_scene_reference(sc, tex, 64);
    CHECK(green(o[row + edge - 2]) > 200);
    CHECK(red(o[row + edge - 2]) < 50);
    CHECK(green(o[row + edge - 7]) < 10);
    CHECK(red(o[row + edge + 2]) > 200); // the fill stays on top
    // Glow of 6 px (3 texels): decreasing with distance, zero beyond.
    sc.effects = {};
    sc.effects.glow_radius = 6;
    std::vector<std::uint32_t> gl = render_scene_reference(sc, tex, 64);
    CHECK(green(gl[row + edge - 2]) > green(gl[row + edge - 4]));
    CHECK(green(gl[row + edge - 4]) > 0);
    CHECK(green(gl[row + edge - 8]) == 0);
    // Shadow moved 6 px (3 texels) right: it shows past the fill's right edge, not its left.
    sc.effects = {};
    sc.effects.shadow_offset[0] = 6;
    sc.effects.shadow_color[2] = 1, sc.effects.shadow_color[3] = 1; // opaque blue
    std::vector<std::uint32_t> sh = render_scene_reference(sc, tex, 64);
    int right = 127;
    while (right > 64 && red(plain[row + right]) < 128)
        --right;
    CHECK(((sh[row + right + 4] >> 16) & 255) > 200); // blue past the fill's right edge
    CHECK(((sh[row + edge - 2] >> 16) & 255) == 0);   // none past its left edge
    // The kernels agree on all three.
    sc.effects.outline_width = 4;
    sc.effects.glow_radius = 6;
    CHECK(test::max_channel_diff(render(sc, PoolBackend::Buffer, FrameBackend::Buffer, tex),
                                 render_scene_reference(sc, tex, 64)) <= 1);
    // Sizes past what the texture holds are clamped: 20 px of glow = 3.5 texels here.
    Scene wide = sc, capped = sc;
    wide.effects.glow_radius = 20;
    capped.effects.glow_radius = 7;
    CHECK(render_scene_reference(wide, tex, 64) == render_scene_reference(capped, tex, 64));
    // Out-of-range styles are refused.
    sc.effects.glow_radius = -1;
    CHECK_THROWS_AS(render_scene_reference(sc, tex, 64), noc::Error);
}

TEST_CASE("depth decides the order, not submission", "[raster][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Scene sc;
    sc.width = 128;
    sc.height = 128;
    GlyphInstance far, near;
    far.texture = near.texture = 3; // 'O' of Carter One: a solid ring
    far.x = near.x = 64, far.y = near.y = 64;
    far.size = near.size = 120;
    far.depth = 0.8f, near.depth = 0.2f;
    far.color[0] = 1, far.color[1] = 0, far.color[2] = 0, far.color[3] = 1;        // opaque red
    near.color[0] = 0, near.color[1] = 0, near.color[2] = 1, near.color[3] = 0.5f; // half blue
    sc.instances = {far, near};
    std::vector<std::uint32_t> a = render(sc, PoolBackend::Buffer, FrameBackend::Buffer, tex);
    sc.instances = {near, far};
    std::vector<std::uint32_t> b = render(sc, PoolBackend::Buffer, FrameBackend::Buffer, tex);
    CHECK(a == b);
    // Find a pixel deep inside the ring: blue at half over opaque red.
    int hits = 0;
    for (std::uint32_t px : a)
        if ((px & 255) > 120 && (px & 255) < 136 && ((px >> 16) & 255) > 120 &&
            ((px >> 16) & 255) < 136)
            ++hits;
    CHECK(hits > 500);
    CHECK(a == render_scene_reference(sc, tex, 64));
    // With the far instance in front instead, the pixels are pure red.
    sc.instances[1].depth = 0.1f; // `far` (now second) comes nearest
    std::vector<std::uint32_t> c = render(sc, PoolBackend::Buffer, FrameBackend::Buffer, tex);
    int red = 0;
    for (std::uint32_t px : c)
        red += (px & 255) == 255 && ((px >> 16) & 255) == 0;
    CHECK(red > 500);
}

TEST_CASE("off-screen, edge-hanging and rotated instances", "[raster][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Scene sc;
    sc.width = 100;
    sc.height = 70;
    auto add = [&](float x, float y, float size, float rot) {
        GlyphInstance g;
        g.texture = static_cast<std::uint32_t>(sc.instances.size() % 4);
        g.x = x, g.y = y, g.size = size, g.rotation = rot, g.depth = float(sc.instances.size());
        sc.instances.push_back(g);
    };
    add(-500, 30, 40, 0);      // entirely off screen
    add(0, 0, 50, 0.3f);       // over the top-left corner
    add(100, 35, 60, -1.0f);   // over the right edge
    add(50, 70, 45, 2.5f);     // over the bottom edge
    add(50, 35, 30, 3.14159f); // upside down in the middle
    check_against(
        sc, tex, render_scene_reference(sc, tex, 64),
        {{PoolBackend::Buffer, FrameBackend::Buffer}, {PoolBackend::Image, FrameBackend::Image}},
        false);
}

TEST_CASE("an empty scene is the background; 100,000 instances render", "[raster]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Scene empty;
    empty.width = 64;
    empty.height = 32;
    empty.background[0] = 1.0f, empty.background[1] = 0.5f, empty.background[2] = 0.0f;
    for (std::uint32_t px : render(empty, PoolBackend::Buffer, FrameBackend::Buffer, tex))
        REQUIRE(px == (255u | (128u << 8) | (0u << 16) | (255u << 24)));

    SceneSettings ss;
    ss.instances = 100000;
    Scene big = generate_scene(ss, 4);
    Setup s(PoolBackend::Buffer, tex);
    Rasterizer r(test::runtime(), PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Span);
    r.set_scene(big, s.slots);
    RasterTimings t = r.render(s.pool);
    std::vector<std::uint32_t> f1 = r.read_frame();
    CHECK(t.pairs >= 100000);
    r.render(s.pool);
    CHECK(r.read_frame() == f1); // deterministic despite atomics in binning
    std::size_t lit = 0;
    for (std::uint32_t px : f1)
        lit += (px & 0xFFFFFF) != 0;
    CHECK(lit > f1.size() / 2); // 100k glyphs cover most of the frame
    // A crop of the frame equals the reference on the instances that touch it.
    Scene crop;
    crop.width = 48, crop.height = 40;
    for (const GlyphInstance& g : big.instances)
        if (g.x > 700 - 64 && g.x < 748 + 64 && g.y > 500 - 64 && g.y < 540 + 64) {
            GlyphInstance c = g;
            c.x -= 700, c.y -= 500;
            crop.instances.push_back(c);
        }
    std::vector<std::uint32_t> ref = render_scene_reference(crop, tex, 64);
    std::vector<std::uint32_t> part;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 48; ++x)
            part.push_back(f1[std::size_t(500 + y) * 1920 + 700 + x]);
    CHECK(test::max_channel_diff(part, ref) <= 1);
}

TEST_CASE("the rasterizer workload's counts", "[raster][workload]") {
    Scene sc;
    sc.width = 100, sc.height = 50;
    sc.instances.resize(2);
    sc.instances[0].size = 10, sc.instances[1].size = 20;
    CHECK(workload::raster_covered_pixels(sc) == 500);
    // Frame writes 100x50x4, 3 binned pairs of 32x32 list reads of 4 bytes, 16 bytes of texels
    // per covered pixel, 52 bytes of instance data each.
    CHECK(workload::raster_bytes_per_frame(sc, 3) == 20000 + 3 * 32 * 32 * 4 + 500 * 16 + 2 * 52);
}

TEST_CASE("scenes past the rasterizer's bounds are refused before any allocation", "[raster]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Setup s(PoolBackend::Buffer, tex);
    Rasterizer r(test::runtime(), PoolBackend::Buffer, FrameBackend::Buffer);
    Scene sc;
    sc.width = 16385, sc.height = 16;
    CHECK_THROWS_WITH(r.set_scene(sc, s.slots), Catch::Contains("frame size out of range"));
    // Instances that each cover the whole 16384² frame, one more of them than 2^28 tile-list
    // entries (1 GiB) hold: refused with the count, before any buffer is made.
    sc.width = sc.height = 16384;
    const std::uint64_t tiles = std::uint64_t(16384 / kRasterTile) * (16384 / kRasterTile);
    const std::size_t n = static_cast<std::size_t>((std::uint64_t{1} << 28) / tiles + 1);
    GlyphInstance g;
    g.x = g.y = 8192;
    g.size = 30000;
    sc.instances.assign(n, g);
    try {
        r.set_scene(sc, s.slots);
        FAIL("a scene of " << n << " frame-filling instances at 16384² was accepted");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::InvalidArgument);
        CHECK_THAT(e.what(), Catch::Contains("more than 2^28") &&
                                 Catch::Contains(std::to_string(n) + " instances"));
    }
    // The same instances on a small frame cover its few tiles only: accepted.
    sc.width = sc.height = 256;
    CHECK_NOTHROW(r.set_scene(sc, s.slots));
}

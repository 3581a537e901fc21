// Edit feedback on a frame, end to end on a small baked pack: a target frame of a scene drawn
// from bolder textures pulls the scene's glyphs towards it through the rasterizer (the loss falls,
// the frame comes closer), glyphs the scene does not draw stay bit-identical, repeats agree bit
// for bit, texture mode leaves the pack alone. Bad input is refused before any work.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/feedback/scene_edit.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/render/rasterizer.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace noc;

namespace {

const NocPack& pack() {
    static const NocPack p = test::quick_bake("Arimo-Regular.ttf", {U'o', U'l', U'e', U'x'}, 5);
    return p;
}

// 60 instances of glyphs 0..2 (glyph 3 is never drawn), with an outline.
Scene scene() {
    SceneSettings ss;
    ss.instances = 60;
    ss.width = 240;
    ss.height = 140;
    ss.min_size = 24;
    ss.max_size = 72;
    ss.seed = 9;
    Scene sc = generate_scene(ss, 3);
    sc.effects.outline_width = 1;
    return sc;
}

// The scene drawn from the pack's textures made bolder (every texel + delta).
std::vector<std::uint32_t> bolder_frame(const NocPack& p, const Scene& sc, float delta) {
    Runtime& rt = test::runtime();
    PackTextures tex(rt, {&p}, all_pack_glyphs({&p}), 0, PoolBackend::Buffer);
    std::vector<float> all = tex.read();
    const std::size_t n = std::size_t(p.texture_size) * p.texture_size;
    for (std::size_t g = 0; g < tex.count(); ++g) {
        std::vector<float> t(all.begin() + g * n, all.begin() + (g + 1) * n);
        for (float& v : t)
            v = std::min(1.0f, v + delta);
        tex.pool().write(tex.slots()[g], t);
    }
    Rasterizer r(rt, PoolBackend::Buffer, FrameBackend::Buffer);
    r.set_scene(sc, tex.slots());
    r.render(tex.pool(), 0.5f, static_cast<float>(p.spread));
    return r.read_frame();
}

EditSettings settings(EditMode mode) {
    EditSettings s;
    s.mode = mode;
    s.iterations = 40; // at the scene form's default learning rate
    return s;
}

std::vector<float> model_of(const NocPack& p, std::uint32_t g) {
    return CacheBufferLayout(p.config, std::uint32_t(p.glyphs.size())).gather_model(g, p.params);
}

} // namespace

TEST_CASE("a scene edit pulls the scene's glyphs towards the target frame", "[feedback][scene]") {
    Scene sc = scene();
    std::vector<std::uint32_t> target = bolder_frame(pack(), sc, 0.04f);
    NocPack a = pack(), b = pack();
    SceneEditResult r = edit_scene(test::runtime(), a, sc, target, settings(EditMode::Cache));
    CHECK(r.glyphs == 3);
    INFO("loss " << r.first_loss << " -> " << r.last_loss << ", PSNR " << r.psnr_before << " -> "
                 << r.psnr_after);
    CHECK(r.last_loss < 0.5 * r.first_loss);
    CHECK(r.psnr_after > r.psnr_before + 3);
    CHECK(r.seconds_per_step > 0);
    // Every drawn glyph changed; the one the scene does not draw is bit-identical.
    for (std::uint32_t g = 0; g < 3; ++g)
        CHECK(model_of(a, g) != model_of(pack(), g));
    CHECK(model_of(a, 3) == model_of(pack(), 3));
    const std::size_t n = std::size_t(a.texture_size) * a.texture_size;
    CHECK(std::equal(a.masks.begin() + 3 * n, a.masks.end(), pack().masks.begin() + 3 * n));
    // The same edit again: the same bits.
    SceneEditResult r2 = edit_scene(test::runtime(), b, sc, target, settings(EditMode::Cache));
    CHECK(b.params == a.params);
    CHECK(b.masks == a.masks);
    CHECK(r2.last_loss == r.last_loss);
}

TEST_CASE("a scene edit in texture mode edits the texels and leaves the pack alone",
          "[feedback][scene]") {
    Scene sc = scene();
    std::vector<std::uint32_t> target = bolder_frame(pack(), sc, 0.04f);
    NocPack a = pack();
    SceneEditResult r = edit_scene(test::runtime(), a, sc, target, settings(EditMode::Texture));
    CHECK(a.params == pack().params);
    CHECK(a.masks == pack().masks);
    CHECK(r.last_loss < 0.5 * r.first_loss);
    CHECK(r.psnr_after > r.psnr_before + 3);
    CHECK(r.frame.size() == target.size());
}

TEST_CASE("a scene edit refuses bad input before any work", "[feedback][scene][errors]") {
    Scene sc = scene();
    NocPack a = pack();
    std::vector<std::uint32_t> target(std::size_t(sc.width) * sc.height, 0xFF000000u);
    EditSettings s = settings(EditMode::Cache);
    CHECK_THROWS_WITH(edit_scene(test::runtime(), a, sc, std::vector<std::uint32_t>(10), s),
                      Catch::Contains("target frame holds 10 pixels"));
    Scene bad = sc;
    bad.instances[2].texture = 9;
    CHECK_THROWS_WITH(edit_scene(test::runtime(), a, bad, target, s),
                      Catch::Contains("draws glyph 9 of a pack of 4"));
    bad.instances.clear();
    CHECK_THROWS_WITH(edit_scene(test::runtime(), a, bad, target, s),
                      Catch::Contains("no instance"));
    CHECK(a.params == pack().params);
}

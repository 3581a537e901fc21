// The rasterizer's backward pass: the kernels (a cell per pixel and instance, then a gather per
// texel) against the C++ twin (a scatter per pixel), the twin against finite differences of the
// forward twin, stacks deeper than the kernel's chunk, and repeats that agree bit for bit.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/model_reference.hpp"
#include "noc/render/rasterizer_backward.hpp"
#include "noc/render/scene_reference.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace noc;

namespace {

const double kBeta = 0.1, kScale = 1e-2;

std::vector<std::vector<float>> glyph_textures() {
    std::vector<PreparedGlyph> g =
        test::prepared_glyphs("CarterOne-Regular.ttf", {U'A', U'g', U'8'});
    std::vector<std::vector<float>> out;
    for (const SdfGrid& grid : test::exact_grids(test::runtime(), g, 64))
        out.push_back(grid.sdf);
    return out;
}

// The target: the same scene drawn from bolder textures (every texel + delta).
std::vector<float> bolder_target(const Scene& sc, std::vector<std::vector<float>> tex,
                                 float delta) {
    for (std::vector<float>& t : tex)
        for (float& v : t)
            v = std::min(1.0f, v + delta);
    std::vector<double> c = render_scene_composite_reference(sc, tex, 64);
    std::vector<float> out(c.size());
    for (std::size_t i = 0; i < c.size(); ++i)
        out[i] = static_cast<float>(std::clamp(c[i], 0.0, 1.0));
    return out;
}

double scene_loss(const Scene& sc, const std::vector<std::vector<float>>& tex,
                  const std::vector<float>& target) {
    std::vector<double> c = render_scene_composite_reference(sc, tex, 64);
    double loss = 0, d;
    for (std::size_t i = 0; i < c.size(); ++i)
        loss += kScale * ref_smooth_l1(c[i] - target[i], kBeta, &d);
    return loss;
}

Scene test_scene(std::uint32_t n, std::uint64_t seed, bool effects) {
    SceneSettings ss;
    ss.instances = n;
    ss.width = 160;
    ss.height = 100;
    ss.min_size = 24;
    ss.max_size = 80;
    ss.seed = seed;
    Scene sc = generate_scene(ss, 3);
    sc.background[0] = 0.2f;
    for (std::size_t i = 0; i < sc.instances.size(); i += 2)
        sc.instances[i].color[3] = 0.7f;
    if (effects) {
        sc.effects.outline_width = 1.5f;
        sc.effects.outline_color[1] = 0.8f;
        sc.effects.glow_radius = 3;
        sc.effects.glow_color[3] = 0.5f;
        sc.effects.shadow_offset[0] = 2, sc.effects.shadow_offset[1] = 1.5f;
        sc.effects.shadow_softness = 1.5f;
        sc.effects.shadow_color[3] = 0.6f;
    }
    return sc;
}

// Kernel and twin: the losses within float rounding, every texel's gradient within 2e-3 of the
// largest (float against double, and a clamp's kink can fall either side of a sample).
void check_kernel_against_twin(const Scene& sc, const std::vector<std::vector<float>>& tex) {
    std::vector<float> target = bolder_target(sc, tex, 0.03f);
    SceneLossGradient want = scene_loss_backward_reference(sc, tex, 64, target, kBeta, kScale);
    RasterizerBackward rb(test::runtime());
    rb.set_scene(sc, static_cast<std::uint32_t>(tex.size()));
    rb.set_target(target);
    SceneLossGradient got = rb.loss_gradient(tex, 64, kBeta, kScale);
    REQUIRE(want.loss > 0);
    CHECK(got.loss == Approx(want.loss).epsilon(1e-4));
    double peak = 0, worst = 0;
    for (std::size_t t = 0; t < tex.size(); ++t)
        for (std::size_t i = 0; i < tex[t].size(); ++i) {
            peak = test::worst_of(peak, std::fabs(want.texels[t][i]));
            worst = test::worst_of(worst, std::fabs(got.texels[t][i] - want.texels[t][i]));
        }
    REQUIRE(peak > 0);
    CHECK(worst <= 2e-3 * peak);
}

} // namespace

TEST_CASE("rasterizer backward kernels match their C++ twin", "[raster][feedback][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    SECTION("fill only") {
        check_kernel_against_twin(test_scene(25, 3, false), tex);
    }
    SECTION("with shadow, glow and outline") {
        check_kernel_against_twin(test_scene(25, 4, true), tex);
    }
    SECTION("stacks deeper than a chunk") {
        // 40 translucent instances over one spot: every pixel there walks three chunks.
        Scene sc = test_scene(40, 5, true);
        for (std::size_t i = 0; i < sc.instances.size(); ++i) {
            GlyphInstance& g = sc.instances[i];
            g.x = 80 + float(i % 5), g.y = 50 + float(i % 3), g.size = 60;
            g.color[3] = 0.15f;
            g.depth = float(i % 7);
        }
        check_kernel_against_twin(sc, tex);
    }
}

TEST_CASE("rasterizer backward twin matches finite differences", "[raster][feedback][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    for (bool effects : {false, true}) {
        INFO((effects ? "effects" : "fill only"));
        Scene sc = test_scene(12, 9, effects);
        std::vector<float> target = bolder_target(sc, tex, 0.03f);
        SceneLossGradient g = scene_loss_backward_reference(sc, tex, 64, target, kBeta, kScale);
        CHECK(g.loss == Approx(scene_loss(sc, tex, target)).epsilon(1e-12));
        // The texels with the largest gradients, and some chosen at random.
        std::vector<std::pair<std::size_t, std::size_t>> picks;
        for (std::size_t t = 0; t < tex.size(); ++t) {
            std::size_t best = 0;
            for (std::size_t i = 0; i < tex[t].size(); ++i)
                if (std::fabs(g.texels[t][i]) > std::fabs(g.texels[t][best])) best = i;
            picks.push_back({t, best});
        }
        SplitMix64 r(17);
        for (int k = 0; k < 12; ++k)
            picks.push_back({r.next() % tex.size(), r.next() % tex[0].size()});
        const float h = 2e-4f;
        int checked = 0;
        for (auto [t, i] : picks) {
            std::vector<std::vector<float>> a = tex, b = tex;
            a[t][i] += h;
            b[t][i] -= h;
            double fd = (scene_loss(sc, a, target) - scene_loss(sc, b, target)) /
                        (double(a[t][i]) - double(b[t][i]));
            INFO("texture " << t << " texel " << i);
            CHECK(g.texels[t][i] == Approx(fd).margin(1e-6).epsilon(0.02));
            checked += g.texels[t][i] != 0;
        }
        CHECK(checked >= 3); // the largest gradients are not zero
    }
}

TEST_CASE("rasterizer backward repeats bit for bit", "[raster][feedback][portable]") {
    std::vector<std::vector<float>> tex = glyph_textures();
    Scene sc = test_scene(30, 6, true);
    RasterizerBackward rb(test::runtime());
    rb.set_scene(sc, 3);
    rb.set_target(bolder_target(sc, tex, 0.02f));
    SceneLossGradient a = rb.loss_gradient(tex, 64, kBeta, kScale);
    SceneLossGradient b = rb.loss_gradient(tex, 64, kBeta, kScale);
    CHECK(a.loss == b.loss);
    CHECK(a.texels == b.texels);
}

TEST_CASE("rasterizer backward refuses bad targets and textures", "[raster][feedback][errors]") {
    RasterizerBackward rb(test::runtime());
    Scene sc = test_scene(5, 1, false);
    rb.set_scene(sc, 3);
    CHECK_THROWS_WITH(rb.set_target(std::vector<float>(10, 0.5f)),
                      Catch::Contains("not 4 for each"));
    std::vector<float> t(std::size_t(sc.width) * sc.height * 4, 0.5f);
    t[7] = 2;
    CHECK_THROWS_WITH(rb.set_target(t), Catch::Contains("outside [0, 1]"));
    CHECK_THROWS_WITH(rb.set_scene(sc, 0), Catch::Contains("1 to 2^20 textures"));
    sc.instances[0].texture = 5;
    CHECK_THROWS_WITH(rb.set_scene(sc, 3), Catch::Contains("names texture 5"));
}

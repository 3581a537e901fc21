// The Gaussian-splatting baseline in the real-time scene: the kernel frame against its C++
// twin (render_scene_opacity_reference with ref_gaussian_opacity_at), refusals, the empty
// frame, and (hidden) a benchmark-sized timing.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/baseline/gaussian_reference.hpp"
#include "noc/baseline/gaussian_scene.hpp"
#include "noc/baseline/scene_opacity_reference.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace noc;

namespace {

// `glyphs` glyphs of `count` random splats over [-2, size + 2]² (some hang over the square's
// edges), scales across the bounds, any angle, opacities from faint to saturated.
GaussianModels random_models(std::uint32_t glyphs, int count, int size, std::uint64_t seed) {
    GaussianModels m;
    m.config.count = count;
    m.size = size;
    m.glyphs = glyphs;
    SplitMix64 r(seed);
    const double lo = gaussian_log_min_scale(m.config), hi = gaussian_log_max_scale(m.config);
    m.params.resize(std::size_t(glyphs) * m.config.total_params());
    for (std::size_t i = 0; i < m.params.size(); i += kGaussianParams) {
        float* g = &m.params[i];
        g[0] = static_cast<float>(-2 + r.uniform() * (size + 4));
        g[1] = static_cast<float>(-2 + r.uniform() * (size + 4));
        g[2] = static_cast<float>(lo - 0.2 + r.uniform() * (hi - lo + 0.4)); // past both bounds
        g[3] = static_cast<float>(lo + r.uniform() * (hi - lo) * 0.6);
        g[4] = static_cast<float>(r.uniform() * 7 - 3.5);
        g[5] = static_cast<float>(-4 + r.uniform() * 9);
    }
    return m;
}

// A small frame of `n` instances of `glyphs` glyphs: sizes log-uniform in [8, 64] px, any
// rotation and depth, some over the frame's edges, some semi-transparent, on a translucent
// background.
Scene small_scene(std::uint32_t glyphs, int n, std::uint64_t seed) {
    Scene s;
    s.width = 200;
    s.height = 120;
    const float bg[4] = {0.1f, 0.2f, 0.3f, 0.8f};
    std::copy(bg, bg + 4, s.background);
    SplitMix64 r(seed);
    for (int i = 0; i < n; ++i) {
        GlyphInstance g;
        g.texture = static_cast<std::uint32_t>(r.uniform() * glyphs) % glyphs;
        g.x = static_cast<float>(-20 + r.uniform() * 240);
        g.y = static_cast<float>(-20 + r.uniform() * 160);
        g.size = static_cast<float>(8 * std::pow(8.0, r.uniform()));
        g.rotation = static_cast<float>(r.uniform() * 6.2832);
        g.depth = static_cast<float>(r.uniform());
        for (int c = 0; c < 3; ++c)
            g.color[c] = static_cast<float>(r.uniform());
        g.color[3] = i % 3 == 0 ? 0.6f : 1.0f;
        s.instances.push_back(g);
    }
    return s;
}

std::vector<std::uint32_t> twin(const GaussianModels& m, const Scene& s) {
    const std::size_t pp = m.config.total_params();
    std::vector<std::vector<double>> glyph(m.glyphs);
    for (std::uint32_t g = 0; g < m.glyphs; ++g)
        glyph[g].assign(m.params.begin() + g * pp, m.params.begin() + (g + 1) * pp);
    return render_scene_opacity_reference(
        s, m.size, [&](std::uint32_t t, double u, double v, double) {
            return ref_gaussian_opacity_at(m.config, glyph.at(t), m.size, u * m.size,
                                           (1 - v) * m.size);
        });
}

} // namespace

TEST_CASE("gaussian scene frame matches its C++ twin", "[baseline][gaussian][scene][portable]") {
    GaussianModels m = random_models(3, 300, 32, 7);
    Scene s = small_scene(3, 30, 8);
    std::vector<std::uint32_t> want = twin(m, s);
    std::size_t lit = 0;
    for (std::uint32_t p : want)
        lit += p != want[0];
    CHECK(lit > want.size() / 10); // the glyphs cover a good part of the frame
    // The default grid, one that does not divide the square, and a single cell (every splat in
    // every pixel's list): the grid changes the work, not the picture.
    for (int cells : {kGaussianSceneCells, 5, 1}) {
        INFO(cells << " cells a side");
        GaussianSceneRenderer r(test::runtime(), m, cells);
        CHECK(r.cell_entries() >= std::uint64_t(m.glyphs) * 200); // most splats touch the square
        r.set_scene(s);
        RasterTimings t = r.render();
        CHECK(t.pairs >= s.instances.size() / 2);
        std::vector<std::uint32_t> got = r.read_frame();
        REQUIRE(got.size() == want.size());
        CHECK(test::max_channel_diff(got, want) <= 1);
    }
}

TEST_CASE("gaussian scene refuses what it cannot draw", "[baseline][gaussian][scene]") {
    GaussianModels m = random_models(3, 40, 16, 3);
    GaussianSceneRenderer r(test::runtime(), m);
    CHECK(test::error_kind_of([&] { r.read_frame(); }) == ErrorKind::InvalidArgument);
    CHECK(test::error_kind_of([&] { r.render(); }) == ErrorKind::InvalidArgument);
    Scene s = small_scene(3, 4, 1);
    s.instances[2].texture = 3;
    try {
        r.set_scene(s);
        FAIL("accepted a missing glyph");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::InvalidArgument);
        CHECK(std::string(e.what()).find("instance 2") != std::string::npos);
    }
    CHECK(test::error_kind_of([&] { r.render(); }) == ErrorKind::InvalidArgument);
    CHECK(test::error_kind_of([&] { GaussianSceneRenderer(test::runtime(), m, 0); }) ==
          ErrorKind::InvalidArgument);
    GaussianModels bad = m;
    bad.params.pop_back();
    CHECK(test::error_kind_of([&] { GaussianSceneRenderer(test::runtime(), bad); }) ==
          ErrorKind::InvalidArgument);
}

TEST_CASE("gaussian scene without instances is the background", "[baseline][gaussian][scene]") {
    GaussianModels m = random_models(2, 40, 16, 4);
    GaussianSceneRenderer r(test::runtime(), m);
    Scene s = small_scene(2, 0, 1);
    r.set_scene(s);
    RasterTimings t = r.render();
    CHECK(t.pairs == 0);
    std::vector<std::uint32_t> got = r.read_frame();
    // Premultiplied (0.1, 0.2, 0.3) * 0.8 and 0.8, rounded.
    const std::uint32_t bg = 20u | 41u << 8 | 61u << 16 | 204u << 24;
    REQUIRE(got.size() == std::size_t(s.width) * s.height);
    CHECK(std::count(got.begin(), got.end(), bg) == std::ptrdiff_t(got.size()));
    CHECK(test::max_channel_diff(got, twin(m, s)) == 0);
}

// Hidden: the benchmark's scenes (bench_render.cpp) with 62 glyphs of random default-count
// models, at grids of 8, 16 and 32 cells a side. Run with "[.gaussian-scene-timing]".
TEST_CASE("gaussian scene timing at 1920x1080", "[.gaussian-scene-timing]") {
    GaussianModels m = random_models(62, GaussianConfig{}.count, 64, 1);
    for (int cells : {8, 16, kGaussianSceneCells}) {
        GaussianSceneRenderer r(test::runtime(), m, cells);
        std::cout << cells << " cells a side: " << r.cell_entries() << " entries ("
                  << double(r.cell_entries()) / (62.0 * cells * cells) << " a cell)\n";
        for (std::uint32_t n : {500u, 5000u}) {
            SceneSettings ss;
            ss.instances = n;
            r.set_scene(generate_scene(ss, 62));
            r.render(); // warm-up
            for (int k = 0; k < 2; ++k) {
                RasterTimings t = r.render();
                std::cout << "  " << n << " instances: bin " << t.bin_s * 1e3 << " ms, shade "
                          << t.shade_s * 1e3 << " ms, total " << t.total_s * 1e3 << " ms, pairs "
                          << t.pairs << "\n";
            }
        }
    }
}

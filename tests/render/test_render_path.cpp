#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/geometry/glyph_fit.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

std::vector<float> glyph_texture(char32_t c, const std::string& font_file) {
    FontFace font(test::font_path(font_file));
    GlyphOutline g = font.load_char(c);
    PreparedShape p = prepare_shape(transform_shape(g.shape, fit_glyph(g.bounds)));
    SdfSampler sampler(test::runtime());
    return sampler.sample_grids(sampler.upload({&p}), 64)[0].sdf;
}

// Hardware texture filtering on GPUs uses ~8-bit interpolation weights; PoCL filters in float.
double tolerance() {
    return test::runtime().info().is_gpu ? 0.05 : 2e-4;
}

double max_diff(const std::vector<float>& a, const std::vector<float>& b) {
    REQUIRE(a.size() == b.size());
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        m = test::worst_of(m, double(std::fabs(a[i] - b[i])));
    return m;
}

} // namespace

TEST_CASE("render kernel (image2d) matches the C++ twin", "[render][portable]") {
    std::vector<float> tex = glyph_texture(U'R', "EBGaramond-Regular.ttf");
    RenderPath path(test::runtime());
    for (auto [w, h] : {std::pair<int, int>{512, 512}, {64, 64}, {200, 120}, {7, 13}}) {
        INFO(w << "x" << h);
        std::vector<float> k = path.render(tex, 64, w, h);
        std::vector<float> r = render_alpha_reference(tex, 64, w, h);
        CHECK(max_diff(k, r) <= tolerance());
    }
}

TEST_CASE("render reference follows the alpha-test formula", "[render]") {
    // A texture that is a horizontal ramp: sdf(i) = (i + 0.5) / 4 clipped, so bilinear
    // sampling with texel centres and clamp to edge is checkable by hand.
    std::vector<float> tex(4 * 4);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            tex[r * 4 + c] = 0.25f * static_cast<float>(c) + 0.125f;
    RenderSettings s;
    s.pixels_per_texel = 1.0f / 16.0f; // below 1/(2r) = 1/8: the fill takes k = 1/8, o = sdf
    std::vector<float> out = render_alpha_reference(tex, 4, 8, 1, s);
    // Pixel x samples u = (x + 0.5) / 2 - 0.5 texels: x = 0 is left of texel 0's centre (clamp).
    auto o = [](double sdf) { return (sdf - 0.5) * 8 * 0.125 + 0.5; };
    CHECK(out[0] == Approx(o(0.125)));
    CHECK(out[1] == Approx(o(0.125 + 0.25 * 0.25)));
    CHECK(out[7] == Approx(o(0.875)));
    // Default k: 8 pixels per texel for 64 -> 512.
    CHECK(render_pixels_per_texel(RenderSettings{}, 64, 512, 512) == 8.0f);
    // Drawn ever smaller, a texture of pure exterior draws nothing and pure interior everything
    // (with k below 1/(2r) they would draw 0.5 -+ r k).
    for (float k : {0.01f, 0.1f, 0.125f, 1.0f}) {
        s.pixels_per_texel = k;
        CHECK(render_alpha_reference(std::vector<float>(16, 0.0f), 4, 8, 8, s)[9] == 0.0f);
        CHECK(render_alpha_reference(std::vector<float>(16, 1.0f), 4, 8, 8, s)[9] == 1.0f);
    }
    // The opacity crosses 0.5 on the outline and is clipped a texel's 1/(2rk) away.
    std::vector<float> flat(64 * 64, 0.5f);
    CHECK(render_alpha_reference(flat, 64, 16, 16)[0] == Approx(0.5));
}

TEST_CASE("render kernel picks the right layer of an image2d_array", "[render]") {
    std::vector<std::vector<float>> layers = {glyph_texture(U'A', "Arimo-Regular.ttf"),
                                              glyph_texture(U'g', "Arimo-Regular.ttf"),
                                              glyph_texture(U'8', "CarterOne-Regular.ttf")};
    RenderPath path(test::runtime());
    for (int layer = 0; layer < 3; ++layer) {
        INFO("layer " << layer);
        std::vector<float> k = path.render_array_layer(layers, 64, layer, 256, 256);
        for (int other = 0; other < 3; ++other) {
            double d = max_diff(k, render_alpha_reference(layers[other], 64, 256, 256));
            if (other == layer)
                CHECK(d <= tolerance());
            else
                CHECK(d > 0.5);
        }
    }
}

TEST_CASE("render rejects inconsistent sizes", "[render][errors]") {
    RenderPath path(test::runtime());
    CHECK_THROWS_AS(path.render(std::vector<float>(10), 64, 8, 8), Error);
    CHECK_THROWS_AS(render_alpha_reference(std::vector<float>(64 * 64), 64, 0, 8), Error);
}

TEST_CASE("foreground and background blend by the opacity", "[render]") {
    // blend(fore, back, o) = fore o + back (1 - o): with a background other than black, a
    // wrong background factor shows. The kernel (every backend) against the twin, and the
    // twin against the formula at a fully inside, a fully outside and an edge pixel.
    std::vector<float> tex = glyph_texture(U'o', "Arimo-Regular.ttf");
    RenderSettings s;
    s.foreground = 0.8f;
    s.background = 0.3f;
    RenderPath path(test::runtime());
    std::vector<float> ref = render_alpha_reference(tex, 64, 128, 128, s);
    CHECK(max_diff(path.render(tex, 64, 128, 128, s), ref) <= tolerance());
    TexturePool pool(test::runtime(), 64, PoolBackend::Buffer);
    PoolSlot slot = pool.allocate(1)[0];
    pool.write(slot, tex);
    CHECK(max_diff(path.render_slot(pool, slot, 128, 128, s), ref) <= tolerance());
    CHECK(ref[0] == Approx(0.3).margin(1e-6)); // a corner: outside
    bool inside = false, edge = false;
    for (std::size_t i = 0; i < ref.size(); ++i) {
        inside = inside || std::fabs(ref[i] - 0.8f) < 1e-6f;
        edge = edge || (ref[i] > 0.35f && ref[i] < 0.75f);
        REQUIRE(ref[i] >= 0.3f - 1e-6f);
        REQUIRE(ref[i] <= 0.8f + 1e-6f);
    }
    CHECK(inside);
    CHECK(edge);
}

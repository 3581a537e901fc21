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

TEST_CASE("render kernel (image2d) matches the C++ twin", "[render]") {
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
    s.pixels_per_texel = 1.0f / 16.0f; // o = (sdf - 0.5) * 0.5 + 0.5, never clipped here
    std::vector<float> out = render_alpha_reference(tex, 4, 8, 1, s);
    // Pixel x samples u = (x + 0.5) / 2 - 0.5 texels: x = 0 is left of texel 0's centre (clamp).
    auto o = [](double sdf) { return (sdf - 0.5) * 0.5 + 0.5; };
    CHECK(out[0] == Approx(o(0.125)));
    CHECK(out[1] == Approx(o(0.125 + 0.25 * 0.25)));
    CHECK(out[7] == Approx(o(0.875)));
    // Default k: 8 pixels per texel for 64 -> 512.
    CHECK(render_pixels_per_texel(RenderSettings{}, 64, 512, 512) == 8.0f);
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

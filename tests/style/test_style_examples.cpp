// The example styles (examples/styles/*.json, what `noc render --style` and `noc scene --style`
// draw) rendered by the rasterizer over an SDF whose distance is known at every pixel, against
// colours worked out by hand from docs/style-graphs.md: the fill's colour deep inside the ink,
// the background far outside, and each band's colour and falloff inside its band. No twin here:
// the twin and the generated code share style_math, so a wrong number there fools a comparison.
#include "support/test_helpers.hpp"

#include "noc/render/rasterizer.hpp"
#include "noc/style/style_file.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace noc;

namespace {

constexpr int kSize = 64; // texture side, frame side and instance size: one pixel per texel

std::string example_style(const std::string& name) {
    return std::string(NOC_EXAMPLE_STYLE_DIR) + "/" + name;
}

// A half-plane SDF: distance d = x - 32 texels (positive inside, to the right), stored as the
// textures store it, 1/2 + d / (2r) clamped to [0, 1]. One instance of size 64 centred on a 64 x
// 64 frame samples texel x exactly at pixel column x (u = (x + 1/2) / 64), so pixel x sees
// d = x - 32, saturated at |d| = r.
std::vector<float> half_plane(float spread) {
    std::vector<float> t(std::size_t(kSize) * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            t[std::size_t(y) * kSize + x] =
                std::clamp(0.5f + float(x - 32) / (2 * spread), 0.0f, 1.0f);
    return t;
}

const float kBackground[3] = {0.2f, 0.3f, 0.4f};

// The frame of one instance drawn with `style` over the half plane (em_texels: 50).
std::vector<std::uint32_t> render_example(const StyleGraph& style, float spread) {
    Scene sc;
    sc.width = sc.height = kSize;
    std::copy(kBackground, kBackground + 3, sc.background);
    GlyphInstance g;
    g.x = g.y = 32;
    g.size = kSize;
    g.em_texels = 50;
    sc.instances.push_back(g);
    sc.styles = {style};
    sc.margin = 4;
    TexturePool pool(test::runtime(), kSize, PoolBackend::Buffer);
    std::vector<PoolSlot> slots = pool.allocate(1);
    pool.write(slots[0], half_plane(spread));
    Rasterizer r(test::runtime(), PoolBackend::Buffer, FrameBackend::Buffer, ShadeShape::Pixel);
    r.set_scene(sc, slots);
    r.render(pool, 0.5f, spread);
    return r.read_frame();
}

int channel(const std::vector<std::uint32_t>& f, int x, int y, int k) {
    return int((f[std::size_t(y) * kSize + x] >> (8 * k)) & 0xFF);
}

// Pixel (x, y) holds the straight colour `want` (0..1 per channel) within 1/255 (the frame's
// rounding plus float arithmetic).
void check_pixel(const std::vector<std::uint32_t>& f, int x, int y, const double want[3],
                 int tolerance = 1) {
    for (int k = 0; k < 3; ++k) {
        INFO("pixel (" << x << ", " << y << ") channel " << k << ": got " << channel(f, x, y, k)
                       << ", want " << want[k] * 255);
        CHECK(std::abs(channel(f, x, y, k) - want[k] * 255) <= tolerance + 0.5);
    }
}

// `a` of colour c over the background.
void over_background(double a, const double c[3], double out[3]) {
    for (int k = 0; k < 3; ++k)
        out[k] = a * c[k] + (1 - a) * kBackground[k];
}

double hex(int v) {
    return v / 255.0;
}

} // namespace

TEST_CASE("examples/styles/glow10.json: an orange glow falling off as (1 + d/w)^2 under white",
          "[style][style-examples]") {
    const StyleGraph style = read_style_file(example_style("glow10.json"));
    const double orange[3] = {1, hex(0x80), 0};
    const double white[3] = {1, 1, 1};
    const double bg[3] = {kBackground[0], kBackground[1], kBackground[2]};
    {
        INFO("spread 16: the 10 px radius is 10 texels, within the 15.5 an SDF of spread 16 holds");
        const auto f = render_example(style, 16);
        for (int y : {3, 31, 60}) {
            // Deep inside: the white fill's layer covers the glow.
            for (int x : {34, 40, 63})
                check_pixel(f, x, y, white);
            // At the edge (d = 0) the fill's coverage is 1/2 over the glow's full orange.
            const double edge[3] = {1, 0.5 * 1 + 0.5 * hex(0x80), 0.5};
            check_pixel(f, 32, y, edge);
            // In the band (d < 0): orange at (1 + d/10)^2 over the background.
            for (int d : {-1, -2, -5, -8, -9}) {
                double want[3];
                over_background((1 + d / 10.0) * (1 + d / 10.0), orange, want);
                check_pixel(f, 32 + d, y, want);
            }
            // Past the radius: the background.
            for (int x : {0, 10, 22})
                check_pixel(f, x, y, bg);
        }
    }
    {
        INFO("spread 4: the glow reaches r - 1/2 = 3.5 texels, where the SDF still has a slope");
        const auto f = render_example(style, 4);
        for (int d : {-1, -2, -3}) {
            double want[3];
            over_background((1 + d / 3.5) * (1 + d / 3.5), orange, want);
            check_pixel(f, 32 + d, 20, want);
        }
        check_pixel(f, 28, 20, bg);
        check_pixel(f, 5, 20, bg);
        check_pixel(f, 40, 20, white);
    }
}

TEST_CASE("examples/styles/neon.json: magenta glow, white-hot core, the inner glow added",
          "[style][style-examples]") {
    const StyleGraph style = read_style_file(example_style("neon.json"));
    const auto f = render_example(style, 16);
    const double bg[3] = {kBackground[0], kBackground[1], kBackground[2]};
    const double magenta[3] = {1, hex(0x2A), hex(0xD0)};
    for (int y : {2, 33, 61}) {
        // The glow: 0.12 em of 50 texels = 6 texels, at layer opacity 0.85. The outline (0.012
        // em = 0.6 texels, its ramp ending at d = -1.1) and the fill do not reach d <= -2.
        for (int d : {-2, -3, -4, -5}) {
            double want[3];
            over_background(0.85 * (1 + d / 6.0) * (1 + d / 6.0), magenta, want);
            check_pixel(f, 32 + d, y, want);
        }
        for (int x : {0, 12, 26})
            check_pixel(f, x, y, bg);
        // d = 1 texel = 0.02 em: the edge ramp's second stop, #FFB0F0, covering what is under
        // it; then added: #FFE0FA at 0.6 (1 - d / 1.5)^2 (the inner glow, 0.03 em = 1.5 texels).
        // The frame is opaque there, so "add" gives A + a min(1 - A, C) = A + a (1 - A) as
        // A + C >= 1 in every channel.
        const double A[3] = {1, hex(0xB0), hex(0xF0)};
        const double a = 0.6 * (1 - 1 / 1.5) * (1 - 1 / 1.5);
        double want[3];
        for (int k = 0; k < 3; ++k)
            want[k] = A[k] + a * (1 - A[k]);
        check_pixel(f, 33, y, want);
        // From d = 2.25 texels (0.045 em) on the ramp is white and the inner glow has ended.
        const double white[3] = {1, 1, 1};
        for (int x : {35, 45, 63})
            check_pixel(f, x, y, white);
    }
}

TEST_CASE("examples/styles/metal.json: the steel gradient top to bottom, lit flat, streaked",
          "[style][style-examples]") {
    const StyleGraph style = read_style_file(example_style("metal.json"));
    const auto f = render_example(style, 16);
    const double bg[3] = {kBackground[0], kBackground[1], kBackground[2]};
    // The drop shadow (0.03, 0.04 em off = 1.5, 2 texels, 1.5 soft) and the outline (1 texel)
    // end before d = -6.
    for (int y : {5, 40})
        for (int x : {0, 15, 25})
            check_pixel(f, x, y, bg);
    // Deep inside (d >= 2, the bevel's depth 0.04 em) the face is flat: diffuse L.z / L.z = 1,
    // so shade 1, plus the specular 0.7 H.z^20 with H.z = 0.8815 (worked out in
    // test_style_math.cpp): 0.7 * 0.8815^20 = 0.0562. The gradient, rotated -90 degrees, is
    // t = v = (y + 1/2) / 64 over stops 0 #F4F6F8, 0.45 #8C939C, 0.55 #5E646C, 1 #D8DCE0. The
    // noise layer multiplies by 1 - 0.45 + 0.45 n with n in [#7A/255, 1]: a factor in
    // [0.7653, 1], which brackets each channel.
    const double stops[4][4] = {{0, hex(0xF4), hex(0xF6), hex(0xF8)},
                                {0.45, hex(0x8C), hex(0x93), hex(0x9C)},
                                {0.55, hex(0x5E), hex(0x64), hex(0x6C)},
                                {1, hex(0xD8), hex(0xDC), hex(0xE0)}};
    const double specular = 0.7 * std::pow(0.8815, 20);
    const double low = 1 - 0.45 + 0.45 * hex(0x7A);
    for (int y : {2, 12, 24, 31, 40, 52, 62}) {
        const double t = (y + 0.5) / kSize;
        int i = 0;
        while (i < 2 && t > stops[i + 1][0])
            ++i;
        const double w = (t - stops[i][0]) / (stops[i + 1][0] - stops[i][0]);
        for (int x : {40, 50, 60})
            for (int k = 0; k < 3; ++k) {
                const double e = std::min(
                    1.0, stops[i][k + 1] + (stops[i + 1][k + 1] - stops[i][k + 1]) * w + specular);
                INFO("pixel (" << x << ", " << y << ") channel " << k << ": " << channel(f, x, y, k)
                               << " in [" << low * e * 255 << ", " << e * 255 << "]");
                CHECK(channel(f, x, y, k) >= low * e * 255 - 1.5);
                CHECK(channel(f, x, y, k) <= e * 255 + 1.5);
            }
    }
}

TEST_CASE("examples/styles/canvas.json: nothing drawn far outside the glyph",
          "[style][style-examples]") {
    const StyleGraph style = read_style_file(example_style("canvas.json"));
    const auto f = render_example(style, 16);
    const double bg[3] = {kBackground[0], kBackground[1], kBackground[2]};
    // The shadow (0.02, 0.025 em = 1, 1.25 texels off, 1 soft) and the 1.25-texel outline end
    // before d = -4.
    for (int y : {0, 30, 63})
        for (int x : {0, 14, 27})
            check_pixel(f, x, y, bg);
    // Deep inside the paint covers the background: an opaque fill, so the result is not it.
    int inked = 0;
    for (int y = 0; y < kSize; ++y)
        inked += std::fabs(channel(f, 50, y, 2) - kBackground[2] * 255.0) > 4 ||
                 std::fabs(channel(f, 50, y, 0) - kBackground[0] * 255.0) > 4;
    CHECK(inked == kSize);
}

// The C API's frames (noc_render_text) against the C++ library's (TextRenderer) of the same pack
// and settings, pixel for pixel: RGBA8 byte for byte, and GRAY8 as the Rec. 709 luma of the C++
// frame's pixels (0.2126 R + 0.7152 G + 0.0722 B, to the nearest integer), with coloured text on
// coloured backgrounds, one half transparent. (tests/capi/capi_renders.cmake compares the C
// program's frames with `noc render` the same way.)
#include "support/test_helpers.hpp"

#include "noc/capi/noc_c.h"
#include "noc/pipeline/text_renderer.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

using namespace noc;

namespace {

struct Case {
    const char* text;
    float px;
    float color[4], background[4];
    float padding;
};

std::vector<std::uint8_t> capi_frame(noc_renderer* r, const Case& c, noc_pixel_format format,
                                     int& w, int& h) {
    noc_render_settings s = noc_render_settings_default();
    std::memcpy(s.color, c.color, sizeof s.color);
    std::memcpy(s.background, c.background, sizeof s.background);
    s.padding = c.padding;
    REQUIRE(noc_render_text(r, c.text, c.px, &s, format, nullptr, 0, &w, &h) == NOC_OK);
    std::vector<std::uint8_t> out(std::size_t(w) * h * std::size_t(format));
    REQUIRE(noc_render_text(r, c.text, c.px, &s, format, out.data(), out.size(), &w, &h) == NOC_OK);
    return out;
}

} // namespace

TEST_CASE("C API frames are the C++ renderer's, RGBA8 byte for byte and GRAY8 as their luma",
          "[capi][render]") {
    const std::string font = test::font_path("Arimo-Regular.ttf");
    const auto dir = test::scratch_dir("capi-frames");
    const std::string path = (dir / "ab.nocpack").string();
    write_nocpack(path, test::quick_bake("Arimo-Regular.ttf", {U'a', U'b'}, 11));
    const NocPack pack = read_nocpack(path);

    noc_context* ctx = nullptr;
    REQUIRE(noc_context_create(nullptr, &ctx) == NOC_OK);
    noc_pack* cpack = nullptr;
    REQUIRE(noc_pack_open(path.c_str(), &cpack) == NOC_OK);
    noc_renderer* r = nullptr;
    REQUIRE(noc_renderer_create(ctx, cpack, font.c_str(), &r) == NOC_OK);
    TextRenderer cpp(test::runtime(), {pack}, font);

    // Colours in whole 1/255 steps; the C API's defaults (white on opaque black) too.
    const Case cases[] = {
        {"abba",
         32,
         {1, 128 / 255.0f, 32 / 255.0f, 1},
         {32 / 255.0f, 64 / 255.0f, 96 / 255.0f, 1},
         5},
        {"baab",
         27,
         {16 / 255.0f, 224 / 255.0f, 64 / 255.0f, 128 / 255.0f},
         {200 / 255.0f, 200 / 255.0f, 200 / 255.0f, 1},
         16},
        {"ab", 40, {1, 1, 1, 1}, {0, 0, 0, 1}, 16},
    };
    for (const Case& c : cases) {
        INFO(c.text << " at " << c.px << " px");
        TextStyle style;
        style.size_px = c.px;
        std::memcpy(style.color, c.color, sizeof style.color);
        FrameStyle frame;
        std::memcpy(frame.background, c.background, sizeof frame.background);
        frame.padding = c.padding;
        const Rgba8Image want = cpp.render(c.text, style, frame);

        int w = 0, h = 0;
        const std::vector<std::uint8_t> rgba = capi_frame(r, c, NOC_PIXELS_RGBA8, w, h);
        REQUIRE(w == want.width);
        REQUIRE(h == want.height);
        std::size_t differ = 0, ink = 0, levels_seen = 0;
        bool level[256] = {};
        for (std::size_t i = 0; i < want.pixels.size(); ++i)
            for (int k = 0; k < 4; ++k)
                differ += rgba[4 * i + k] != ((want.pixels[i] >> (8 * k)) & 0xFF);
        CHECK(differ == 0);

        const std::vector<std::uint8_t> gray = capi_frame(r, c, NOC_PIXELS_GRAY8, w, h);
        REQUIRE(gray.size() == want.pixels.size());
        double worst = 0;
        for (std::size_t i = 0; i < want.pixels.size(); ++i) {
            const std::uint32_t p = want.pixels[i];
            const double luma =
                0.2126 * (p & 0xFF) + 0.7152 * ((p >> 8) & 0xFF) + 0.0722 * ((p >> 16) & 0xFF);
            worst = std::max(worst, std::fabs(gray[i] - luma));
            levels_seen += !level[gray[i]];
            level[gray[i]] = true;
            // The text's core: full coverage, its colour over the background.
            bool core = true;
            for (int k = 0; k < 3; ++k) {
                const double a = c.color[3];
                const double v = (c.color[k] * a + c.background[k] * (1 - a)) * 255;
                core = core && std::fabs(double((p >> (8 * k)) & 0xFF) - v) <= 1;
            }
            ink += core;
        }
        INFO("GRAY8 within " << worst << " of the luma; " << ink << " core pixels");
        CHECK(worst <= 0.5 + 1e-9); // to the nearest integer
        CHECK(ink > 20);            // a frame with text in it
        CHECK(levels_seen > 10);    // and its antialiased edges
    }
    noc_renderer_destroy(r);
    noc_pack_destroy(cpack);
    noc_context_destroy(ctx);
}

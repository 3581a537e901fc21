// The sign of the kernel's distance agrees with FreeType's own rasteriser away from edges.
#include "support/test_helpers.hpp"

#include "noc/font/prepared_glyph.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

TEST_CASE("SDF sign agrees with FT_Outline_Get_Bitmap", "[sdf][kernel][freetype]") {
    const int pixels = 512; // 8 pixels per texel
    const int stride = 4;   // test every fourth pixel centre
    std::vector<std::string> fonts = test::dataset_fonts();
    fonts.push_back(NOC_CFF_TEST_FONT);
    SdfSampler sampler(test::runtime());
    for (const std::string& f : fonts) {
        std::string path = f.find('/') == std::string::npos ? test::font_path(f) : f;
        FontFace font(path);
        std::vector<PreparedGlyph> glyphs;
        for (char32_t c : test::dataset_chars())
            glyphs.push_back(prepare_glyph(font, c));
        std::vector<const PreparedShape*> shapes;
        std::vector<Vec2> pts;
        std::vector<std::uint32_t> owner;
        std::vector<int> expected; // 1 inside, 0 outside, per point
        for (std::uint32_t g = 0; g < glyphs.size(); ++g) {
            shapes.push_back(&glyphs[g].shape);
            std::vector<std::uint8_t> bmp =
                font.rasterize_with_freetype(glyphs[g].outline.glyph_index, glyphs[g].fit, pixels);
            for (int y = 0; y < pixels; y += stride)
                for (int x = 0; x < pixels; x += stride) {
                    std::uint8_t v = bmp[static_cast<std::size_t>(y) * pixels + x];
                    if (v != 0 && v != 255) continue; // an edge pixel
                    pts.push_back({(x + 0.5) / 8.0, 64.0 - (y + 0.5) / 8.0});
                    owner.push_back(g);
                    expected.push_back(v == 255);
                }
        }
        SdfSamples k = sampler.sample_points(sampler.upload(shapes), pts, owner);
        std::size_t checked = 0, disagree = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (std::fabs(k.d[i]) < 0.25f) continue; // FreeType rounds points to 1/64 pixel
            ++checked;
            if ((k.d[i] > 0) != (expected[i] == 1)) {
                ++disagree;
                if (disagree < 5)
                    WARN(f << " " << codepoint_label(glyphs[owner[i]].outline.codepoint) << " at ("
                           << pts[i].x << ", " << pts[i].y << "): d = " << k.d[i]);
            }
        }
        INFO(f << ": " << checked << " points checked");
        CHECK(checked > 100000);
        CHECK(disagree == 0);
    }
}

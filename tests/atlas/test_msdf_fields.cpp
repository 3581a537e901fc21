// Multi-channel atlas fields: the msdf kernel against its C++ twin (point samples of real
// glyphs, and the whole encoded atlas), msdfgen's clash correction on a hand-made clash, and
// the atlas's median reconstructing the true field's sign.
#include "support/test_helpers.hpp"

#include "noc/atlas/atlas_builder.hpp"
#include "noc/atlas/msdf_fields.hpp"
#include "noc/font/font_face.hpp"
#include "noc/sdf/msdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

struct Fixture {
    std::vector<PreparedGlyph> glyphs;
    AtlasLayout layout;
    std::vector<ColouredBoxShape> shapes;
};

Fixture fixture(const std::string& font, const std::u32string& chars, AtlasType type,
                double size = 32) {
    Fixture f;
    f.glyphs = test::prepared_glyphs(font, {chars.begin(), chars.end()});
    std::vector<AtlasGlyph> g;
    for (const PreparedGlyph& p : f.glyphs) {
        AtlasGlyph a;
        a.codepoint = static_cast<std::uint32_t>(p.outline.codepoint);
        a.glyph_index = p.outline.glyph_index;
        a.advance = p.outline.metrics.advance;
        a.bounds = p.outline.bounds;
        g.push_back(a);
    }
    AtlasSettings s;
    s.type = type;
    s.size = size;
    f.layout = layout_atlas(g, FontFace(test::font_path(font)).units_per_em(), s);
    for (std::size_t i = 0; i < f.glyphs.size(); ++i)
        f.shapes.push_back(coloured_box_shape(f.layout, f.layout.glyphs[i],
                                              f.glyphs[i].outline.shape, type == AtlasType::Psdf));
    return f;
}

} // namespace

TEST_CASE("the msdf kernel agrees with its C++ twin", "[atlas][msdf][portable]") {
    // A sans, a serif (its serifs' many small corners) and a display face.
    for (const char* font :
         {"Arimo-Regular.ttf", "EBGaramond-Regular.ttf", "CarterOne-Regular.ttf"}) {
        Fixture f = fixture(font, U"AgQ&kM", AtlasType::Msdf, 32);
        std::vector<const PreparedShape*> ptrs;
        std::vector<std::vector<std::uint32_t>> channels;
        std::vector<Vec2> points;
        std::vector<std::uint32_t> owner;
        for (std::uint32_t i = 0; i < f.shapes.size(); ++i) {
            ptrs.push_back(&f.shapes[i].shape);
            channels.push_back(f.shapes[i].channels);
            const AtlasGlyph& g = f.layout.glyphs[i];
            // A half-pixel grid over the box, offset so no point sits on a pixel centre line.
            for (int y = 0; y < 2 * g.height; ++y)
                for (int x = 0; x < 2 * g.width; ++x) {
                    points.push_back({0.5 * x + 0.07, 0.5 * y + 0.11});
                    owner.push_back(i);
                }
        }
        MsdfSampler sampler(test::runtime());
        auto dev = sampler.sample_points(sampler.upload(ptrs, channels), points, owner);
        // Coordinates are under 128 pixels: 64 float ulps of 128 (2^-16 each) bound the kernel's
        // rounding of a distance. A channel may differ where two edges tie within that (the
        // kernel and twin pick different ones): allowed at 1 value in 10,000 (measured: 1 of
        // 409,104 at 48 px/em on a quarter-pixel grid, none in the other two fonts).
        const double tol = 64 * 128 * std::ldexp(1.0, -23);
        std::size_t off = 0, worst_true = 0;
        for (std::size_t k = 0; k < points.size(); ++k) {
            auto ref =
                msdf_reference(f.shapes[owner[k]].shape, f.shapes[owner[k]].channels, points[k]);
            for (std::size_t c = 0; c < 3; ++c)
                off += std::fabs(ref[c] - dev[k][c]) > tol;
            worst_true += std::fabs(ref[3] - dev[k][3]) > tol;
        }
        INFO(font << ": " << off << " channel values of " << 3 * points.size() << " differ");
        CHECK(worst_true == 0);
        CHECK(off * 10000 <= 3 * points.size());
    }
}

TEST_CASE("the msdf and mtsdf atlases agree with their twin", "[atlas][msdf][portable]") {
    for (AtlasType type : {AtlasType::Psdf, AtlasType::Msdf, AtlasType::Mtsdf}) {
        Fixture f = fixture("Arimo-Regular.ttf", U"AVW&e", type, 24);
        AtlasImages dev = msdf_atlas_fields(test::runtime(), f.layout, f.shapes);
        AtlasImages ref = msdf_atlas_fields_reference(f.layout, f.shapes);
        REQUIRE(dev.channels == atlas_channels(type));
        REQUIRE(dev.pages.size() == ref.pages.size());
        std::size_t off = 0, ramp = 0, n = 0;
        for (std::size_t p = 0; p < dev.pages.size(); ++p)
            for (std::size_t i = 0; i < dev.pages[p].size(); ++i) {
                off += std::fabs(dev.pages[p][i] - ref.pages[p][i]) > 1e-4;
                ramp += ref.pages[p][i] > 0 && ref.pages[p][i] < 1;
                ++n;
            }
        INFO(atlas_type_name(type) << ": " << off << " of " << n << " values differ");
        CHECK(off * 500 <= n);
        CHECK(ramp > 200);
    }
}

TEST_CASE("clash correction equalises the texel farther from the edge", "[atlas][msdf]") {
    // Two texels side by side: channel values (encoded) that jump by more than the threshold
    // in two channels. The left one is farther from the edge (its median-like channel further
    // from 0.5): it becomes its median; the right one keeps its values.
    std::vector<float> box = {0.9f, 0.1f, 0.8f, /**/ 0.2f, 0.7f, 0.55f};
    CHECK(correct_msdf_clashes(box, 2, 1, 3, 0.25) == 1);
    CHECK(box[0] == 0.8f);
    CHECK(box[1] == 0.8f);
    CHECK(box[2] == 0.8f);
    CHECK(box[3] == 0.2f);
    CHECK(box[4] == 0.7f);
    CHECK(box[5] == 0.55f);
    // A smooth field (every channel the same ramp) has no clash; the fourth channel is kept.
    std::vector<float> ramp;
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 4; ++c)
            ramp.push_back(c == 3 ? 9.0f : 0.1f * float(i));
    CHECK(correct_msdf_clashes(ramp, 4, 4, 4, 0.25) == 0);
    CHECK(ramp[3] == 9.0f);
    CHECK_THROWS(correct_msdf_clashes(ramp, 4, 4, 3, 0.25));
}

TEST_CASE("an msdf atlas's median has the true field's sign away from the edge", "[atlas][msdf]") {
    Fixture f = fixture("Arimo-Regular.ttf", U"AMWk&", AtlasType::Mtsdf, 32);
    AtlasImages ref = msdf_atlas_fields_reference(f.layout, f.shapes);
    const int w = f.layout.pages[0].width;
    std::size_t wrong = 0, tested = 0;
    for (const AtlasGlyph& g : f.layout.glyphs)
        for (int y = g.y; y < g.y + g.height; ++y)
            for (int x = g.x; x < g.x + g.width; ++x) {
                const float* p = ref.pages[0].data() + (std::size_t(y) * w + x) * 4;
                // The true distance more than a pixel from the edge (0.25 of the 4-pixel range).
                if (std::fabs(p[3] - 0.5f) < 0.25f) continue;
                ++tested;
                const float m =
                    std::max(std::min(p[0], p[1]), std::min(std::max(p[0], p[1]), p[2]));
                wrong += (m > 0.5f) != (p[3] > 0.5f);
            }
    CHECK(tested > 1000);
    CHECK(wrong == 0);
}

TEST_CASE("a pack's msdf channels come from its font, an mtsdf's alpha from its models",
          "[atlas][msdf]") {
    const std::string font_file = "Arimo-Regular.ttf";
    const std::u32string chars = U"aW";
    std::vector<PreparedGlyph> glyphs =
        test::prepared_glyphs(font_file, {chars.begin(), chars.end()});
    NocPack pack = test::random_glyph_pack(font_file, glyphs, 71);
    FontFace font(test::font_path(font_file));
    auto atlas = [&](AtlasType type, bool from_pack) {
        AtlasOptions o;
        o.settings.type = type;
        o.settings.size = 24;
        o.kerning = false;
        const std::vector<char32_t> c(chars.begin(), chars.end());
        return from_pack ? atlas_from_pack(test::runtime(), pack, font, c, o, PoolBackend::Buffer)
                         : atlas_from_font(test::runtime(), font, c, o);
    };
    const Atlas sdf = atlas(AtlasType::Sdf, true), msdf = atlas(AtlasType::Msdf, true),
                mtsdf = atlas(AtlasType::Mtsdf, true), font_msdf = atlas(AtlasType::Msdf, false);
    REQUIRE(sdf.layout.glyphs.size() == 3); // a, W and the space
    CHECK_FALSE(sdf.layout.glyphs[2].has_box());
    REQUIRE(mtsdf.images.channels == 4);
    const std::vector<float>& s = sdf.images.pages[0];
    const std::vector<float>& m3 = msdf.images.pages[0];
    const std::vector<float>& m4 = mtsdf.images.pages[0];
    REQUIRE(m4.size() == 4 * s.size());
    REQUIRE(m3 == font_msdf.images.pages[0]);
    std::size_t ramp = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        CHECK(m4[4 * i + 3] == s[i]);
        for (std::size_t c = 0; c < 3; ++c)
            CHECK(m4[4 * i + c] == m3[3 * i + c]);
        ramp += s[i] > 0 && s[i] < 1;
    }
    CHECK(ramp > 50);
}

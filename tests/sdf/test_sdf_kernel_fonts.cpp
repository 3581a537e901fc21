// The OpenCL kernel against the double-precision C++ reference on every data-set glyph, at
// the 64×64 texel centres and at random points, plus a CFF (cubic) font.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/prepared_glyph.hpp"
#include "noc/geometry/segment_math.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace noc;

namespace {

// Single-precision kernel against the double-precision twin, in texels. Measured on PoCL over
// the five fonts and FreeSans: at most 7.6e-6 at the texel centres and random points (float
// rounding of distances up to ~64 texels); the bound leaves 4x for other devices' rounding.
constexpr double kTolerance = 3.2e-5;

struct Worst {
    double grid = 0, random = 0;
};

Worst compare_font(const std::string& path, const std::vector<char32_t>& chars) {
    FontFace font(path);
    std::vector<PreparedGlyph> glyphs;
    for (char32_t c : chars)
        glyphs.push_back(prepare_glyph(font, c));
    std::vector<const PreparedShape*> shapes;
    for (const PreparedGlyph& g : glyphs)
        shapes.push_back(&g.shape);

    SdfSampler sampler(test::runtime());
    DeviceShapes dev = sampler.upload(shapes);
    std::vector<SdfGrid> grids = sampler.sample_grids(dev, 64);

    // Random points over the square and, more densely, near the outline.
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> u(0, 64), t(0, 1), off(-1.5, 1.5);
    std::vector<Vec2> pts;
    std::vector<std::uint32_t> owner;
    for (std::uint32_t g = 0; g < glyphs.size(); ++g) {
        for (int i = 0; i < 128; ++i) {
            pts.push_back({u(rng), u(rng)});
            owner.push_back(g);
        }
        const auto& segs = glyphs[g].shape.segments;
        std::uniform_int_distribution<std::size_t> pick(0, segs.size() - 1);
        for (int i = 0; i < 128; ++i) {
            Vec2 p = prepared_point(segs[pick(rng)], t(rng));
            pts.push_back({p.x + off(rng), p.y + off(rng)});
            owner.push_back(g);
        }
    }
    SdfSamples k = sampler.sample_points(dev, pts, owner);

    Worst w;
    for (std::size_t g = 0; g < glyphs.size(); ++g) {
        SdfGrid ref = reference_sdf_grid(glyphs[g].shape, 64, 4.0);
        for (std::size_t i = 0; i < ref.d.size(); ++i) {
            double e = std::fabs(double(grids[g].d[i]) - double(ref.d[i]));
            w.grid = test::worst_of(w.grid, e);
            if (!(e <= kTolerance)) {
                INFO(path << " " << codepoint_label(glyphs[g].outline.codepoint) << " texel " << i
                          << " kernel " << grids[g].d[i] << " reference " << ref.d[i]);
                CHECK(e <= kTolerance);
            }
        }
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
        double e = std::fabs(double(k.d[i]) - signed_distance(glyphs[owner[i]].shape, pts[i]));
        w.random = test::worst_of(w.random, e);
    }
    return w;
}

} // namespace

TEST_CASE("SDF kernel matches the reference on every data-set glyph", "[sdf][kernel][fonts]") {
    for (const std::string& f : test::dataset_fonts()) {
        Worst w = compare_font(test::font_path(f), test::dataset_chars());
        INFO(f << ": max |dd| grid " << w.grid << ", random " << w.random);
        CHECK(w.grid <= kTolerance);
        CHECK(w.random <= kTolerance);
    }
}

TEST_CASE("SDF kernel matches the reference on a CFF font's cubic glyphs", "[sdf][kernel][cff]") {
    Worst w = compare_font(NOC_CFF_TEST_FONT, test::dataset_chars());
    INFO("max |dd| grid " << w.grid << ", random " << w.random);
    CHECK(w.grid <= kTolerance);
    CHECK(w.random <= kTolerance);
}

TEST_CASE("cubic glyphs keep within the conversion tolerance", "[sdf][cff]") {
    // The prepared quadratics stay within 1e-3 em of the cubic outline (docs/design.md, "Glyph
    // space"): sample the cubics and check that the prepared shape's boundary distance is tiny
    // there.
    FontFace font(NOC_CFF_TEST_FONT);
    PreparedGlyph g = prepare_glyph(font, U'S');
    double em_in_texels = g.fit.scale * font.units_per_em();
    double worst = 0;
    for (const Contour& c : g.outline.shape.contours)
        for (const Segment& s : c.segments)
            for (int i = 0; i <= 16; ++i) {
                Vec2 p = g.fit.to_texel(segment_point(s, i / 16.0));
                worst = test::worst_of(worst, boundary_distance(g.shape, p));
            }
    CHECK(worst / em_in_texels <= 1e-3);
    CHECK(worst <= 2e-4); // texels: the default tolerance is 1e-4
}

// Atlas fields: the exact field's kernel path against its C++ twin; a pack's field against
// the twin of inference resampled the same way; and the mapping of atlas pixels into a model's
// fit domain, checked with the exact SDF standing in for a perfect model.
#include "support/assertions.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include "noc/atlas/atlas_fields.hpp"
#include "noc/inference/mask_refinement.hpp"
#include "noc/inference/reference_texture.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pipeline/infer.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

const std::string kFont = "Arimo-Regular.ttf";

struct Fixture {
    std::vector<PreparedGlyph> glyphs; // at the pack's 64-texel fit
    AtlasLayout layout;
    std::vector<PreparedShape> shapes; // in box pixels
};

Fixture fixture(const std::u32string& chars, double size, double pxrange = 4) {
    Fixture f;
    f.glyphs = test::prepared_glyphs(kFont, {chars.begin(), chars.end()});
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
    s.size = size;
    s.pxrange = pxrange;
    f.layout = layout_atlas(g, 2048, s);
    for (std::size_t i = 0; i < f.glyphs.size(); ++i)
        f.shapes.push_back(box_shape(f.layout, f.layout.glyphs[i], f.glyphs[i].outline.shape));
    return f;
}

std::vector<std::uint32_t> identity(std::size_t n) {
    std::vector<std::uint32_t> out(n);
    for (std::uint32_t i = 0; i < n; ++i)
        out[i] = i;
    return out;
}

// Largest difference between two atlases and how many pixels lie strictly inside (0, 1).
double worst_difference(const AtlasImages& a, const AtlasImages& b, std::size_t* ramp = nullptr) {
    REQUIRE(a.pages.size() == b.pages.size());
    double worst = 0;
    std::size_t n = 0;
    for (std::size_t p = 0; p < a.pages.size(); ++p) {
        REQUIRE(a.pages[p].size() == b.pages[p].size());
        for (std::size_t i = 0; i < a.pages[p].size(); ++i) {
            worst = test::worst_of(worst, std::fabs(double(a.pages[p][i]) - b.pages[p][i]));
            n += b.pages[p][i] > 0 && b.pages[p][i] < 1;
        }
    }
    if (ramp) *ramp = n;
    return worst;
}

} // namespace

TEST_CASE("the exact atlas field agrees with its C++ twin", "[atlas][fields][portable]") {
    Fixture f = fixture(U"AgQ&", 24);
    AtlasImages dev = exact_atlas_fields(test::runtime(), f.layout, f.shapes);
    AtlasImages ref = exact_atlas_fields_reference(f.layout, f.shapes);
    std::size_t ramp = 0;
    CHECK(worst_difference(dev, ref, &ramp) <= 1e-4);
    CHECK(ramp > 200);
    // Inside is greater: the centre of 'Q''s bowl is outside the ink, a point of its stroke in.
    const AtlasGlyph& o = f.layout.glyphs[2];
    const std::vector<float>& page = ref.pages[static_cast<std::size_t>(o.page)];
    const float centre =
        page[std::size_t(o.y + o.height / 2) * f.layout.pages[0].width + o.x + o.width / 2];
    CHECK(centre == 0.0f);
}

TEST_CASE("a pack's atlas field is its inference resampled into the boxes", "[atlas][fields]") {
    for (double size : {20.0, 96.0}) {
        Fixture f = fixture(U"aW", size);
        NocPack p = test::random_glyph_pack(kFont, f.glyphs, 70);
        const int N = atlas_infer_size(f.layout, p, identity(2));
        INFO("size " << size << ", inferred at " << N);
        if (size < 30)
            CHECK(N == 64); // never below the trained size
        else
            CHECK(N > 64);
        AtlasImages dev =
            pack_atlas_fields(test::runtime(), f.layout, p, identity(2), PoolBackend::Buffer);
        // The twin: the double-precision network at N (masks refined from the coarse pass the
        // way pack textures do), resampled by the same function.
        InferredTextures coarse = infer(test::runtime(), p);
        std::vector<std::uint8_t> masks =
            N == 64 ? p.masks
                    : refine_masks(coarse.texels, p.masks, 64, N,
                                   atlas_refine_texels(f.layout, p, identity(2)) / (2 * p.spread));
        AtlasImages ref;
        for (const AtlasPage& pg : f.layout.pages)
            ref.pages.emplace_back(std::size_t(pg.width) * pg.height, 0.0f);
        CacheBufferLayout cl(p.config, 2);
        const std::size_t n = std::size_t(N) * N;
        for (std::uint32_t g = 0; g < 2; ++g) {
            std::vector<std::uint8_t> m(masks.begin() + g * n, masks.begin() + (g + 1) * n);
            std::vector<float> tex =
                reference_texture(p.config, cl.gather_model(g, p.params), m, N);
            const AtlasGlyph& ag = f.layout.glyphs[g];
            std::vector<float> box(std::size_t(ag.width) * ag.height);
            resample_model_box(f.layout, ag, p.glyphs[g], p, tex.data(), N, box.data());
            place_box(f.layout, ag, box, ref);
        }
        // A texel's error 1e-5 of the normalised value, scaled into atlas distance units.
        CHECK(worst_difference(dev, ref) <= 1e-3);
    }
}

TEST_CASE("atlas pixels map into the model's fit domain", "[atlas][fields]") {
    // A perfect model is the exact SDF of the glyph's fit square: sampled at N by the SDF kernel
    // (spread r N / 64 texels, the model's normalisation), resampled into the boxes it must give
    // the exact atlas field up to bilinear error, within the model's range.
    Fixture f = fixture(U"Rg", 48);
    AtlasImages exact = exact_atlas_fields_reference(f.layout, f.shapes);
    NocPack p = test::random_glyph_pack(kFont, f.glyphs, 70); // only its glyph table is used
    for (int N : {96, 384}) {
        std::vector<PreparedGlyph> atN;
        for (const PreparedGlyph& g : f.glyphs)
            atN.push_back(prepare_glyph(g.outline, N, 4.0 * N / 64));
        SdfSampler sampler(test::runtime());
        std::vector<SdfGrid> grids =
            sampler.sample_grids(sampler.upload(test::shapes_of(atN)), N, 4.0 * N / 64);
        AtlasImages mapped;
        for (const AtlasPage& pg : f.layout.pages)
            mapped.pages.emplace_back(std::size_t(pg.width) * pg.height, 0.0f);
        for (std::size_t g = 0; g < f.glyphs.size(); ++g) {
            const AtlasGlyph& ag = f.layout.glyphs[g];
            std::vector<float> box(std::size_t(ag.width) * ag.height);
            resample_model_box(f.layout, ag, p.glyphs[g], p, grids[g].sdf.data(), N, box.data());
            place_box(f.layout, ag, box, mapped);
        }
        double worst = 0, sum = 0;
        std::size_t compared = 0;
        for (std::size_t i = 0; i < exact.pages[0].size(); ++i) {
            const float e = exact.pages[0][i];
            if (!(e > 0.1f && e < 0.9f)) continue; // within the model's range at this size
            double d = std::fabs(double(mapped.pages[0][i]) - e);
            worst = test::worst_of(worst, d);
            sum += d;
            ++compared;
        }
        // Bilinear error only: it shrinks as N grows (measured: worst 0.039, mean 6.8e-4 at 96;
        // 0.0083 and 3.3e-5 at 384), where half a texel of misplacement would stay at ~1e-2.
        const double mean = sum / static_cast<double>(compared);
        INFO("N " << N << " worst " << worst << " mean " << mean);
        CHECK(compared > 300);
        CHECK(worst <= (N < 200 ? 0.05 : 0.012));
        CHECK(mean <= (N < 200 ? 1.5e-3 : 1e-4));
    }
}

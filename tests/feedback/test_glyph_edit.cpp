// Edit feedback end to end on a small baked pack: an edit moves the glyph's render to the target
// (emboldened, or with a disc where the mask said exterior), leaves every other glyph of the pack
// bit-identical, repeats bit for bit, moves the mask with the outline; texture mode edits only
// the texels. Bad input is refused before any work.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/eval/metrics.hpp"
#include "noc/feedback/glyph_edit.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/render/render_reference.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace noc;

namespace {

constexpr int kFrame = 128; // pixels: k = 2 for the pack's 64 texels (fast on 2 cores)

const NocPack& pack() {
    static const NocPack p = test::quick_bake("Arimo-Regular.ttf", {U'o', U'l'}, 3);
    return p;
}

// The glyph's exact signed distance in pixels of the kFrame frame.
std::vector<double> frame_distance(char32_t c) {
    PreparedGlyph g = test::prepared_glyphs("Arimo-Regular.ttf", {c})[0];
    const double k = double(kFrame) / 64;
    for (PreparedSegment& s : g.shape.segments)
        s.p0 = k * s.p0, s.p1 = k * s.p1, s.p2 = k * s.p2;
    SdfSampler sampler(test::runtime());
    SdfGrid grid = sampler.sample_grids(sampler.upload({&g.shape}), kFrame, 4 * k)[0];
    std::vector<double> d(grid.sdf.size());
    for (std::size_t i = 0; i < d.size(); ++i)
        d[i] = (grid.sdf[i] - 0.5) * 2 * 4 * k;
    return d;
}

// bold texels added to the distance, and optionally a disc of radius r px at (cx, cy).
std::vector<float> target(char32_t c, double bold, double cx = 0, double cy = 0, double r = 0) {
    std::vector<double> d = frame_distance(c);
    std::vector<float> t(d.size());
    for (int y = 0; y < kFrame; ++y)
        for (int x = 0; x < kFrame; ++x) {
            std::size_t i = std::size_t(y) * kFrame + x;
            double o = std::clamp(d[i] + bold * kFrame / 64 + 0.5, 0.0, 1.0);
            if (r > 0)
                o = std::max(
                    o, std::clamp(r - std::hypot(x + 0.5 - cx, y + 0.5 - cy) + 0.5, 0.0, 1.0));
            t[i] = static_cast<float>(o);
        }
    return t;
}

EditSettings settings(EditMode mode = EditMode::Cache) {
    EditSettings s;
    s.mode = mode;
    s.iterations = 80;
    s.grid = kFrame;
    s.render_size = kFrame;
    return s;
}

std::vector<float> model_of(const NocPack& p, std::uint32_t g) {
    return CacheBufferLayout(p.config, std::uint32_t(p.glyphs.size())).gather_model(g, p.params);
}

std::vector<std::uint8_t> mask_of(const NocPack& p, std::uint32_t g) {
    const std::size_t n = std::size_t(p.texture_size) * p.texture_size;
    return {p.masks.begin() + g * n, p.masks.begin() + (g + 1) * n};
}

} // namespace

TEST_CASE("an edit emboldens a glyph, and only that glyph", "[feedback][edit]") {
    Runtime& rt = test::runtime();
    std::vector<float> bold = target(U'o', 0.5);
    NocPack a = pack();
    std::vector<EditProgress> progress;
    EditResult r = edit_glyph(rt, a, 0, bold, settings(),
                              [&](const EditProgress& p) { progress.push_back(p); });
    INFO("PSNR " << r.psnr_before << " -> " << r.psnr_after);
    CHECK(r.psnr_before < 25);
    CHECK(r.psnr_after > 35);
    // The render that eval would make of the edited pack is what the edit scored.
    CHECK(psnr(render_pack_glyph(rt, a, 0, kFrame, kFrame), bold) == Approx(r.psnr_after));
    REQUIRE(progress.size() >= 2);
    CHECK(progress.back().loss < 0.1 * progress.front().loss);
    CHECK(progress.front().image_loss > 0);
    CHECK(progress.front().rec_loss > 0);
    // Every other glyph: parameters and mask bit-identical; the edited one changed.
    CHECK(model_of(a, 1) == model_of(pack(), 1));
    CHECK(mask_of(a, 1) == mask_of(pack(), 1));
    CHECK(model_of(a, 0) != model_of(pack(), 0));
    // Deterministic: the same edit again gives the same bits.
    NocPack b = pack();
    edit_glyph(rt, b, 0, bold, settings());
    CHECK(b.params == a.params);
    CHECK(b.masks == a.masks);
}

TEST_CASE("an edit of a spread-8 pack aims the pack's 64 grid at the target's distance at that "
          "spread",
          "[feedback][edit]") {
    Runtime& rt = test::runtime();
    BakeOptions o;
    o.training.iterations = 400;
    o.training.batch = 4096;
    o.training.seed = 3;
    o.measure_accuracy = false;
    o.spread = 8;
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    const NocPack wide = bake(rt, font, std::vector<char32_t>{U'o', U'l'}, o).pack;
    REQUIRE(wide.spread == 8);
    NocPack a = wide;
    EditResult r = edit_glyph(rt, a, 0, target(U'o', 0.5), settings());
    INFO("PSNR " << r.psnr_before << " -> " << r.psnr_after);
    CHECK(r.psnr_after > r.psnr_before + 10);
    // The edit scored the render a spread-8 pack draws: the texture at the edit's grid,
    // alpha-tested by the C++ twin with the pack's spread (settings made here, not by the edit);
    // 1e-3: the twin in double against the float kernel the edit scored with.
    RenderSettings rs;
    rs.spread = 8;
    rs.pixels_per_texel = float(kFrame) / 64;
    const std::vector<float> render = render_alpha_reference(
        PackTextures(rt, {&a}, {{0, 0}}, kFrame).read(), kFrame, kFrame, kFrame, rs);
    CHECK(psnr(render, target(U'o', 0.5)) == Approx(r.psnr_after).epsilon(1e-3));

    // The 'o' at the pack's own 64 texels, inferred before and after the edit, against the
    // emboldened glyph's exact distance there, normalised at the pack's spread (independent of
    // the edit: the exact SDF of the outline, 0.5 texels added), and at the default spread 4.
    PreparedGlyph g = test::prepared_glyphs("Arimo-Regular.ttf", {U'o'})[0];
    SdfSampler sampler(rt);
    // Sampled to 16 texels, so that the bold distance is known beyond the pack's spread too.
    const SdfGrid exact = sampler.sample_grids(sampler.upload({&g.shape}), 64, 16)[0];
    const std::vector<float> before = PackTextures(rt, {&wide}, {{0, 0}}, 64).read();
    const std::vector<float> after = PackTextures(rt, {&a}, {{0, 0}}, 64).read();
    double err_before = 0, err_after = 0, err_spread4 = 0, lo = 1, hi = 0, want_lo = 1, want_hi = 0;
    int n = 0;
    for (std::size_t i = 0; i < exact.sdf.size(); ++i) {
        const double d = (exact.sdf[i] - 0.5) * 2 * 16 + 0.5; // texels, the bold outline
        const double want = std::clamp(0.5 + d / 16, 0.0, 1.0);
        lo = std::min(lo, double(after[i])), hi = std::max(hi, double(after[i]));
        want_lo = std::min(want_lo, want), want_hi = std::max(want_hi, want);
        // Within 6 texels of the bold outline: inside the spread, and inside the reach of the
        // target's distance on the edit's frame ((spread + 1) texels).
        if (std::fabs(d) > 6) continue;
        err_before += std::fabs(before[i] - want);
        err_after += std::fabs(after[i] - want);
        err_spread4 += std::fabs(after[i] - std::clamp(0.5 + d / 8, 0.0, 1.0));
        ++n;
    }
    REQUIRE(n > 300);
    err_before /= n, err_after /= n, err_spread4 /= n;
    INFO("mean |error| in the band: " << err_before << " before, " << err_after << " after, "
                                      << err_spread4 << " against spread 4; range " << lo << ".."
                                      << hi << ", the bold glyph's " << want_lo << ".." << want_hi);
    // The SDF's range is the bold glyph's at spread 8 (the stroke's middle is under 8 texels
    // from the outline, so its top stays well below 1); 0.03: a few times the band's mean error
    // after the edit, the worst texel of a model's fit.
    CHECK(std::fabs(lo - want_lo) < 0.03);
    CHECK(std::fabs(hi - want_hi) < 0.03);
    // Before: the bake's own fit plus the 0.5 texels of emboldening (0.5 / 16 = 0.031).
    CHECK(err_before > 0.02);
    // After: the anchor pulled the 64 grid onto the bold distance at spread 8.
    CHECK(err_after < 0.5 * err_before);
    CHECK(err_spread4 > 4 * err_after);
}

TEST_CASE("an edit grows ink where the mask said exterior, and the mask follows",
          "[feedback][edit]") {
    Runtime& rt = test::runtime();
    // A disc of 5 px in the middle of the 'o''s counter, far from the outline and its band.
    std::vector<float> disc = target(U'o', 0, 64, 64, 5);
    NocPack a = pack();
    auto band_near_centre = [](const NocPack& p) {
        int n = 0;
        std::vector<std::uint8_t> m = mask_of(p, 0);
        for (int r = 28; r < 36; ++r)
            for (int c = 28; c < 36; ++c)
                n += m[r * 64 + c] == mask_byte(MaskState::Band);
        return n;
    };
    REQUIRE(band_near_centre(a) == 0);
    EditResult r = edit_glyph(rt, a, 0, disc, settings());
    INFO("PSNR " << r.psnr_before << " -> " << r.psnr_after);
    CHECK(r.psnr_after > r.psnr_before + 10);
    CHECK(band_near_centre(a) > 0);
    // The disc's centre is ink in the render eval makes.
    std::vector<float> after = render_pack_glyph(rt, a, 0, kFrame, kFrame);
    CHECK(after[64 * kFrame + 64] > 0.99f);
}

TEST_CASE("texture mode edits the texels and leaves the pack alone", "[feedback][edit]") {
    Runtime& rt = test::runtime();
    std::vector<float> bold = target(U'l', 0.5);
    NocPack a = pack();
    EditResult r = edit_glyph(rt, a, 1, bold, settings(EditMode::Texture));
    INFO("PSNR " << r.psnr_before << " -> " << r.psnr_after);
    CHECK(r.psnr_after > r.psnr_before + 10);
    CHECK(a.params == pack().params);
    CHECK(a.masks == pack().masks);
    REQUIRE(r.texture.size() == std::size_t(kFrame) * kFrame);
    CHECK(psnr(render_edited_texture(rt, a, r.texture, settings(EditMode::Texture)), bold) ==
          Approx(r.psnr_after));
}

TEST_CASE("an edit refuses bad input before any work", "[feedback][edit]") {
    Runtime& rt = test::runtime();
    NocPack a = pack();
    std::vector<float> ok(std::size_t(kFrame) * kFrame, 0.0f);
    auto kind = [&](std::uint32_t glyph, std::vector<float> t, EditSettings s) {
        return test::error_kind_of([&] { edit_glyph(rt, a, glyph, t, s); });
    };
    CHECK(kind(2, ok, settings()) == ErrorKind::InvalidArgument); // no such glyph
    CHECK(kind(0, std::vector<float>(100, 0.0f), settings()) == ErrorKind::InvalidArgument);
    std::vector<float> nan = ok;
    nan[5] = std::nanf("");
    CHECK(kind(0, nan, settings()) == ErrorKind::InvalidArgument);
    std::vector<float> big = ok;
    big[5] = 1.5f;
    CHECK(kind(0, big, settings()) == ErrorKind::InvalidArgument);
    EditSettings s = settings();
    s.iterations = 0;
    CHECK(kind(0, ok, s) == ErrorKind::InvalidArgument);
    s = settings();
    s.image_weight = s.rec_weight = 0;
    CHECK(kind(0, ok, s) == ErrorKind::InvalidArgument);
    CHECK(a.params == pack().params);
    CHECK(test::error_kind_of([] { parse_edit_mode("pixels"); }) == ErrorKind::InvalidArgument);
}

TEST_CASE("the glyph an edit means is found by character or glyph index", "[feedback][edit]") {
    const NocPack& p = pack(); // o, l
    CHECK(find_edit_glyph(p, U'o', -1, "p.nocpack") == 0);
    CHECK(find_edit_glyph(p, U'l', -1, "p.nocpack") == 1);
    CHECK(find_edit_glyph(p, 0, p.glyphs[1].glyph_index, "p.nocpack") == 1);
    // By index, the character is not looked at.
    CHECK(find_edit_glyph(p, U'z', p.glyphs[0].glyph_index, "p.nocpack") == 0);
    CHECK_THROWS_WITH(find_edit_glyph(p, U'z', -1, "p.nocpack"),
                      "p.nocpack: the pack has no U+007A");
    CHECK_THROWS_WITH(find_edit_glyph(p, 0, 99999, "p.nocpack"),
                      "p.nocpack: the pack has no glyph 99999");
    CHECK(test::error_kind_of([&] { find_edit_glyph(p, U'z', -1, "x"); }) ==
          ErrorKind::MissingGlyph);
}

TEST_CASE("a batch edit gives each glyph what its own edit gives", "[feedback][edit]") {
    Runtime& rt = test::runtime();
    std::vector<float> o = target(U'o', 0.5), l = target(U'l', 0.5);
    NocPack both = pack(), alone = pack();
    EditSettings s = settings();
    s.iterations = 30;
    EditBatchResult b = edit_glyphs(rt, both, {{0, o, {}}, {1, l, {}}}, s);
    REQUIRE(b.psnr_after.size() == 2);
    EditResult r0 = edit_glyph(rt, alone, 0, o, s);
    EditResult r1 = edit_glyph(rt, alone, 1, l, s);
    CHECK(both.params == alone.params); // bit for bit: no sum crosses glyphs
    CHECK(both.masks == alone.masks);
    CHECK(b.psnr_after[0] == r0.psnr_after);
    CHECK(b.psnr_after[1] == r1.psnr_after);
    CHECK(test::error_kind_of([&] {
              edit_glyphs(rt, both, {{0, o, {}}, {0, o, {}}}, s);
          }) == ErrorKind::InvalidArgument); // one glyph twice
}

// fp16 packs against their fp32 originals, per font of the data set: every stored parameter is
// the nearest half of the fp32 one (checked from the half format's definition, not through
// half_float.cpp), the textures a converted pack infers differ from the fp32 pack's by no more
// than that rounding can move the network's output, and the Table 1 score (cache reference)
// loses no more than that texture difference allows.
#include "support/test_helpers.hpp"

#include "noc/eval/evaluation.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/pipeline/infer.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace noc;

namespace {

// Half precision keeps 11 significant bits down to 2^-14, then steps of 2^-24 (subnormals): the
// spacing of halves about x, and whether h is a half at all.
double half_spacing(double x) {
    const int e = x == 0 ? -15 : std::ilogb(x);
    return std::ldexp(1.0, std::max(e, -14) - 10);
}
bool is_half(double h) {
    if (h == 0) return true;
    const double steps = h / half_spacing(h);
    return steps == std::floor(steps) && std::fabs(h) <= 65504;
}

// A bake's pack rewritten at fp16 and read back: what `noc convert --precision fp16` does.
NocPack converted_to_fp16(const NocPack& pack, const std::string& name) {
    const auto dir = test::scratch_dir("fp16-" + name);
    NocPack p = pack;
    p.storage.precision = ParamPrecision::Fp16;
    write_nocpack((dir / "fp16.nocpack").string(), p);
    return read_nocpack((dir / "fp16.nocpack").string());
}

} // namespace

TEST_CASE("fp16 packs: per font, the rounding, the texels and the Table 1 cost are bounded",
          "[pack][fp16][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    BakeOptions opt;
    opt.training.iterations = 250;
    opt.training.batch = 2048;
    opt.training.decay_every = 100;
    opt.measure_accuracy = false;
    const double u = std::ldexp(1.0, -11); // a half's relative rounding error, at most
    for (const std::string& file : test::dataset_fonts()) {
        INFO(file);
        FontFace font(test::font_path(file));
        EvalFont f32;
        f32.stem = font.stem();
        f32.glyphs = prepare_glyphs(font, std::vector<char32_t>{U'g'});
        f32.pack = bake(rt, font, f32.glyphs, opt).pack;
        EvalFont f16 = f32;
        f16.pack = converted_to_fp16(f32.pack, f32.stem);
        REQUIRE(f16.pack.storage.precision == ParamPrecision::Fp16);
        const std::vector<float>& p32 = f32.pack.params;
        const std::vector<float>& p16 = f16.pack.params;
        REQUIRE(p16.size() == p32.size());

        // 1. Each parameter is a half, and the nearest one: within half a spacing.
        std::size_t not_half = 0, not_nearest = 0, changed = 0;
        for (std::size_t i = 0; i < p32.size(); ++i) {
            not_half += !is_half(p16[i]);
            not_nearest += std::fabs(double(p16[i]) - p32[i]) > half_spacing(p32[i]) / 2;
            changed += p16[i] != p32[i];
        }
        CHECK(not_half == 0);
        CHECK(not_nearest == 0);
        CHECK(changed > p32.size() / 2); // trained floats are rarely halves already

        // 2. Texels. Rounding scales each grid value, weight and bias by (1 + e), |e| <= u. The
        // encoding is a bilinear (non-negative) blend of grid values, ReLU is 1-Lipschitz and
        // the clamp to [0, 1] too, so by induction over the encoding and the layers' weights
        // and biases the output moves by at most ((1 + u)^(2 layers + 1) - 1) A, where A is the
        // output of the same network with every parameter replaced by its magnitude (the
        // network of |W|, |b| on |grid|). Plus both passes' own fp32 arithmetic: sums of < 2^7
        // terms of size <= A, 2^7 2^-24 A each.
        const InferredTextures t32 = infer(rt, f32.pack), t16 = infer(rt, f16.pack);
        REQUIRE(t32.texels.size() == t16.texels.size());
        const ModelConfig& c = f32.pack.config;
        const CacheBufferLayout layout(c, std::uint32_t(f32.pack.glyphs.size()));
        std::vector<float> abs_model = layout.gather_model(0, p32);
        for (float& v : abs_model)
            v = std::fabs(v);
        const int S = t32.size;
        const double growth = std::pow(1 + u, 2 * c.layer_count() + 1) - 1;
        double worst = 0, worst_ratio = 0;
        std::size_t over = 0;
        for (int row = 0; row < S; ++row)
            for (int col = 0; col < S; ++col) {
                const std::size_t i = std::size_t(row) * S + col;
                const double d = std::fabs(double(t16.texels[i]) - t32.texels[i]);
                if (d == 0) continue;
                const Vec2 pos{(col + 0.5) / S, (S - row - 0.5) / S}; // the kernels' texel centre
                const double A = ref_mlp_forward(c, abs_model, ref_encode(c, abs_model, pos));
                const double bound = growth * A + 2 * std::ldexp(A + 1, -17);
                over += d > bound;
                worst = std::max(worst, d);
                worst_ratio = std::max(worst_ratio, d / bound);
            }
        INFO("largest texel change " << worst << ", at most " << worst_ratio << " of its bound");
        CHECK(over == 0);
        CHECK(worst > 0); // the rounding reaches the textures at all

        // 3. Table 1 at 64 (cache reference). The render's alpha is clamp((sdf - 1/2) 2 r k +
        // 1/2) of a bilinear texture at k = 512 / 64 pixels a texel, so it moves by at most
        // 2 r k `worst` (and at most 1); by the triangle inequality the fp16 RMSE is at most the
        // fp32 RMSE plus that: cost <= 20 log10(1 + min(1, 2 r k worst) / rmse32).
        EvalSettings settings;
        settings.backend = default_pool_backend(rt.info());
        const EvalReport r32 = evaluate(rt, {f32}, settings);
        const EvalReport r16 = evaluate(rt, {f16}, settings);
        REQUIRE(r32.scores.size() == 1);
        REQUIRE(r16.scores.size() == 1);
        const QualityScores& q32 = r32.scores[0].cache;
        const QualityScores& q16 = r16.scores[0].cache;
        const double k = double(settings.render_size) / S;
        const double shift = std::min(1.0, 2 * f32.pack.spread * k * worst);
        const double allowed = 20 * std::log10(1 + shift / q32.rmse);
        // The renders themselves: no pixel moves more than the texels allow.
        double moved = 0;
        for (std::size_t i = 0; i < r32.renders.candidate[0].size(); ++i)
            moved = std::max<double>(
                moved, std::fabs(r16.renders.candidate[0][i] - r32.renders.candidate[0][i]));
        INFO("Table 1 fp32 " << q32.psnr << " dB, fp16 " << q16.psnr << " dB: cost "
                             << q32.psnr - q16.psnr << " dB, allowed " << allowed
                             << "; render pixels moved up to " << moved << " of " << shift);
        CHECK(moved <= shift + 1e-5); // the render's own fp32 arithmetic
        CHECK(q32.psnr - q16.psnr <= allowed + 1e-6);
        // README, "Smaller packs": fp16 costs full bakes 0.75-2.06 dB of Table 1; a short
        // bake's own error is larger, so the same rounding costs it less.
        CHECK(q32.psnr - q16.psnr <= 2.06);
    }
}

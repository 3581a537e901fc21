// Batch-fused inference against the serial baseline and the C++ reference, the texture pool's
// paging and backends.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/prepared_glyph.hpp"
#include "noc/inference/batch_fused_inference.hpp"
#include "noc/inference/mask_refinement.hpp"
#include "noc/inference/reference_texture.hpp"
#include "noc/model/model_init.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"
#include "support/random_model.hpp"
#include "support/workloads.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

// Models with random grid features (so every input matters) and the masks of real glyphs
// from two fonts.
struct Models {
    ModelConfig config;
    std::vector<std::vector<float>> params;
    std::vector<std::uint8_t> masks;
    int size = 64;
};

Models mixed_models(int count) {
    Models m;
    FontFace a(test::font_path("Arimo-Regular.ttf")),
        b(test::font_path("DancingScript-Regular.ttf"));
    std::vector<PreparedGlyph> glyphs;
    const char32_t chars[] = {U'A', U'g', U'8', U'W', U'e', U'Q'};
    for (int i = 0; i < count; ++i)
        glyphs.push_back(prepare_glyph(i % 2 ? b : a, chars[i % 6]));
    std::vector<const PreparedShape*> shapes;
    for (const PreparedGlyph& g : glyphs)
        shapes.push_back(&g.shape);
    SdfSampler sampler(test::runtime());
    for (const SdfGrid& g : sampler.sample_grids(sampler.upload(shapes), m.size))
        m.masks.insert(m.masks.end(), g.mask.begin(), g.mask.end());
    for (int i = 0; i < count; ++i)
        m.params.push_back(test::random_model(m.config, 50 + i));
    return m;
}

} // namespace

TEST_CASE("BFI equals the serial baseline and the C++ reference", "[bfi]") {
    Models m = mixed_models(6);
    Runtime& rt = test::runtime();
    for (PoolBackend backend : {PoolBackend::Buffer, PoolBackend::Image}) {
        if (backend == PoolBackend::Image && test::lacks(test::Need::Images, "the image pool"))
            continue;
        for (bool stage_local : {false, true}) {
            INFO(pool_backend_name(backend)
                 << (stage_local ? ", local staging" : ", global weights"));
            BfiOptions opt = default_bfi_options(rt.info());
            opt.stage_local = stage_local;
            // A tiny group limit splits the cache into several groups: that must not show.
            CacheBuffer cache(
                rt, m.config, 6,
                [&](std::uint32_t i) -> const std::vector<float>& { return m.params[i]; },
                2 * CacheBufferLayout(m.config, 1).total_bytes());
            REQUIRE(cache.groups().size() == 3);
            TexturePool fused(rt, m.size, backend), serial(rt, m.size, backend);
            std::vector<PoolSlot> slots = fused.allocate(6);
            serial.allocate(6);
            BatchFusedInference bfi(rt, m.config, backend, opt);
            BfiPlan plan = bfi.plan(cache, m.masks, m.size, slots);
            CHECK(plan.fused.size() == 3); // one launch per group (all on one page)
            CHECK(plan.serial.size() == 6);
            bfi.run(plan, cache, fused);
            bfi.run(plan, cache, serial, /*serial=*/true);
            std::size_t n = std::size_t(m.size) * m.size;
            for (std::size_t i = 0; i < 6; ++i) {
                std::vector<float> f = fused.read(slots[i]), s = serial.read(slots[i]);
                std::vector<std::uint8_t> mask(m.masks.begin() + i * n,
                                               m.masks.begin() + (i + 1) * n);
                std::vector<float> r = reference_texture(m.config, m.params[i], mask, m.size);
                CHECK(f == s); // same kernels, same math
                double worst = 0;
                int band = 0;
                for (std::size_t t = 0; t < n; ++t) {
                    worst = test::worst_of(worst, double(std::fabs(f[t] - r[t])));
                    if (mask[t] == 0) REQUIRE(f[t] == 0.0f);
                    if (mask[t] == 2) REQUIRE(f[t] == 1.0f);
                    band += mask[t] == 1;
                }
                CHECK(band > 100);
                CHECK(worst <= 1e-5);
            }
        }
    }
}

TEST_CASE("a group larger than one pool page lands in the right slots", "[bfi][pool]") {
    // 2,100 small models, each with an output that names it: all weights 0, output bias
    // (i + 1) / 4096, so every band texel of model i holds exactly that value.
    ModelConfig c;
    c.levels = 2;
    c.base_resolution = 4;
    c.hidden = 16;
    c.hidden_layers = 1;
    const int size = 8;
    const std::uint32_t N = 2100;
    std::vector<std::vector<float>> params(N, std::vector<float>(c.total_params(), 0.0f));
    std::vector<std::uint8_t> masks(std::size_t(N) * size * size);
    for (std::uint32_t i = 0; i < N; ++i) {
        params[i][packed_layer_offset(c, 1) + std::size_t(c.hidden)] = float(i + 1) / 4096.0f;
        for (int t = 0; t < size * size; ++t)
            masks[std::size_t(i) * size * size + t] = static_cast<std::uint8_t>((t + i) % 3);
    }
    Runtime& rt = test::runtime();
    for (PoolBackend backend : {PoolBackend::Buffer, PoolBackend::Image}) {
        if (backend == PoolBackend::Image && test::lacks(test::Need::Images, "the image pool"))
            continue;
        INFO(pool_backend_name(backend));
        CacheBuffer cache(rt, c, N,
                          [&](std::uint32_t i) -> const std::vector<float>& { return params[i]; });
        TexturePool pool(rt, size, backend);
        REQUIRE(pool.slots_per_page() <= 2048);
        std::vector<PoolSlot> slots = pool.allocate(N);
        CHECK(pool.pages() >= 2);
        BatchFusedInference bfi(rt, c, backend, default_bfi_options(rt.info()));
        BfiPlan plan = bfi.plan(cache, masks, size, slots);
        CHECK(plan.fused.size() == pool.pages());
        bfi.run(plan, cache, pool);
        for (std::uint32_t i = 0; i < N; i += 7) {
            std::vector<float> t = pool.read(slots[i]);
            for (int k = 0; k < size * size; ++k) {
                std::uint8_t mk = masks[std::size_t(i) * size * size + k];
                float want = mk == 0 ? 0.0f : (mk == 2 ? 1.0f : float(i + 1) / 4096.0f);
                REQUIRE(t[k] == want);
            }
        }
    }
}

TEST_CASE("both pool backends give the same renders", "[bfi][pool][render][portable]") {
    Models m = mixed_models(2);
    Runtime& rt = test::runtime();
    CacheBuffer cache(rt, m.config, 2,
                      [&](std::uint32_t i) -> const std::vector<float>& { return m.params[i]; });
    RenderPath path(rt);
    std::vector<std::vector<float>> renders;
    for (PoolBackend backend : {PoolBackend::Buffer, PoolBackend::Image}) {
        TexturePool pool(rt, m.size, backend);
        std::vector<PoolSlot> slots = pool.allocate(2);
        BatchFusedInference bfi(rt, m.config, backend, default_bfi_options(rt.info()));
        bfi.run(bfi.plan(cache, m.masks, m.size, slots), cache, pool);
        renders.push_back(path.render_slot(pool, slots[1], 512, 512));
        // The buffer path matches the C++ render twin on the same texture.
        std::vector<float> ref = render_alpha_reference(pool.read(slots[1]), m.size, 512, 512);
        double worst = 0;
        for (std::size_t i = 0; i < ref.size(); ++i)
            worst = test::worst_of(worst, double(std::fabs(ref[i] - renders.back()[i])));
        CHECK(worst <= (rt.info().is_gpu && backend == PoolBackend::Image ? 0.05 : 2e-4));
    }
    double worst = 0;
    for (std::size_t i = 0; i < renders[0].size(); ++i)
        worst = test::worst_of(worst, double(std::fabs(renders[0][i] - renders[1][i])));
    CHECK(worst <= (rt.info().is_gpu ? 0.05 : 2e-4));
}

TEST_CASE("masks resample by nearest texel", "[bfi][portable]") {
    std::vector<std::uint8_t> m = {0, 1, 2, 1};
    std::vector<std::uint8_t> up = resample_masks(m, 2, 4);
    REQUIRE(up.size() == 16);
    CHECK(up[0] == 0);
    CHECK(up[3] == 1);
    CHECK(up[15] == 1);
    CHECK(up[12] == 2);
}

TEST_CASE("re-inference masks come from the coarse texture", "[bfi][portable]") {
    // A coarse 2x2 texture: left column 0, right column 1; all band.
    std::vector<float> tex = {0.0f, 1.0f, 0.0f, 1.0f};
    std::vector<std::uint8_t> m(4, 1);
    std::vector<std::uint8_t> fine = refine_masks(tex, m, 2, 8, 0.2);
    REQUIRE(fine.size() == 64);
    // Bilinear across the middle: 0 up to the left centre, 1 from the right centre, a ramp
    // between (s = 0.125, 0.375, 0.625, 0.875 at columns 2-5); |s - 0.5| < 0.2 stays band.
    for (int r = 0; r < 8; ++r) {
        CHECK(fine[r * 8 + 0] == 0);
        CHECK(fine[r * 8 + 7] == 2);
        CHECK(fine[r * 8 + 2] == 0);
        CHECK(fine[r * 8 + 3] == 1);
        CHECK(fine[r * 8 + 5] == 2);
        CHECK(fine[r * 8 + 4] == 1);
    }
    CHECK_THROWS_AS(refine_masks(tex, m, 2, 8, 0.0), Error);
}

TEST_CASE("BFI of the benchmark's workload equals the serial baseline", "[bfi][workload]") {
    // bench_bfi's models (62 Arimo masks, shared parameter sets), at a size a test can afford.
    Runtime& rt = test::runtime();
    workload::BfiModels w = workload::bfi_models(rt, 130, 3);
    REQUIRE(w.masks.size() == 130u * 64 * 64);
    CacheBuffer cache(rt, w.config, w.models,
                      [&](std::uint32_t i) -> const std::vector<float>& { return w.model(i); });
    PoolBackend backend = default_pool_backend(rt.info());
    TexturePool fused(rt, w.size, backend), serial(rt, w.size, backend);
    std::vector<PoolSlot> slots = fused.allocate(w.models);
    serial.allocate(w.models);
    BatchFusedInference bfi(rt, w.config, backend, default_bfi_options(rt.info()));
    BfiPlan plan = bfi.plan(cache, w.masks, w.size, slots);
    CHECK(plan.fused.size() == 1);
    CHECK(plan.serial.size() == 130);
    bfi.run(plan, cache, fused);
    bfi.run(plan, cache, serial, true);
    CHECK(fused.read(slots) == serial.read(slots));
    // 2 FLOP per multiply-add of 8->64->64->1 (9,344) and the bilinear gather (64).
    CHECK(workload::bfi_flop_per_band_texel(w.config) == 9408);
}

TEST_CASE("re-inference masks follow a texture that varies in both directions", "[bfi][portable]") {
    // A coarse 16x16 texture of a disc's normalised SDF (varying along rows and columns), all
    // band but for a few exterior and interior texels; the fine masks at 48x48 against an
    // independent evaluation: bilinear by hand at each fine centre in coarse texel units.
    const int from = 16, to = 48;
    std::vector<float> tex(from * from);
    std::vector<std::uint8_t> masks(from * from, 1);
    for (int r = 0; r < from; ++r)
        for (int c = 0; c < from; ++c) {
            double x = c + 0.5 - 9.3, y = from - r - 0.5 - 6.1;
            tex[r * from + c] =
                float(std::clamp(0.5 + (5 - std::sqrt(x * x + y * y)) / 8, 0.0, 1.0));
        }
    masks[0] = 0, masks[from * from - 1] = 2; // non-band coarse texels stay what they are
    const double near = 0.12;
    std::vector<std::uint8_t> fine = refine_masks(tex, masks, from, to, near);
    REQUIRE(fine.size() == std::size_t(to) * to);
    int band = 0, inside = 0, outside = 0;
    for (int r = 0; r < to; ++r)
        for (int c = 0; c < to; ++c) {
            // The fine centre in coarse texel-index coordinates, clamped like the sampler.
            double x = (c + 0.5) * from / to - 0.5, y = (r + 0.5) * from / to - 0.5;
            int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
            double fx = x - x0, fy = y - y0;
            auto at = [&](int cc, int rr) {
                return double(
                    tex[std::clamp(rr, 0, from - 1) * from + std::clamp(cc, 0, from - 1)]);
            };
            double s = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                       fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
            int cr = std::min(from - 1, (r * from + from / 2) / to),
                cc = std::min(from - 1, (c * from + from / 2) / to);
            std::uint8_t coarse = masks[cr * from + cc];
            std::uint8_t want = coarse != 1       ? coarse
                                : s >= 0.5 + near ? 2
                                : s <= 0.5 - near ? 0
                                                  : 1;
            INFO("fine texel " << c << ", " << r << ": value " << s);
            REQUIRE(fine[std::size_t(r) * to + c] == want);
            band += want == 1, inside += want == 2, outside += want == 0;
        }
    CHECK(band > 100);
    CHECK(inside > 100);
    CHECK(outside > 100);
}

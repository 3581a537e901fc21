// Batch-fused inference vs the serial baseline (one launch per model) for N = 500, 5,000 and
// 50,000 models (copies of 62 glyph masks with seeded parameters: speed does not depend on the
// values), with texels/s counted over all texels, achieved GFLOP/s over the band texels the
// network runs on, the device's measured FMA peak, memory, and what the mask saves.
//
//   bench_bfi [--device D] [--sizes 500,5000,50000] [--repeats N] [--backend auto|image|buffer]
#include "bench_util.hpp"
#include "noc/inference/batch_fused_inference.hpp"
#include "support/workloads.hpp"

#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

using namespace noc;

int main(int argc, char** argv) {
    bench::Options args(argc, argv);
    std::string device = args.get("--device"), backend_name = args.get("--backend"),
                sizes = args.get("--sizes", "500,5000,50000");
    int repeats = args.get_int("--repeats", 3, 1);
    try {
        Runtime rt(device);
        PoolBackend backend = parse_pool_backend(backend_name, rt.info());
        ModelConfig config;
        const int S = 64;
        double flop_per_texel = workload::bfi_flop_per_band_texel(config);
        double peak = bench::fma_peak_gflops(rt);
        BfiOptions opt = default_bfi_options(rt.info());
        std::printf("batch-fused inference, model: %s\n", config.describe().c_str());
        std::printf(
            "device: %s (%s); pool backend %s; %s weights; work-group %zu; median of %d runs\n",
            rt.info().name.c_str(), rt.info().platform.c_str(), pool_backend_name(backend),
            opt.stage_local ? "local-staged" : "global", opt.local_size, repeats);
        std::printf("measured FMA peak (8 float16 chains per work-item): %.1f GFLOP/s\n", peak);
        std::printf("FLOP per band texel (encoding + MLP): %.0f\n\n", flop_per_texel);
        std::printf("| N | band share | BFI s | serial s | serial/BFI | Mtexel/s (all) | GFLOP/s | "
                    "%% of peak | no-mask BFI s | mask saves | cache MiB | pool MiB |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        std::stringstream ss(sizes);
        std::string tok;
        while (std::getline(ss, tok, ',')) {
            std::uint32_t N = static_cast<std::uint32_t>(std::stoul(tok));
            // 62 glyph masks (Arimo A-Z a-z 0-9) and 62 parameter sets, repeated.
            workload::BfiModels models = workload::bfi_models(rt, N);
            const std::vector<std::uint8_t>& masks = models.masks;
            CacheBuffer cache(rt, config, N, [&](std::uint32_t i) -> const std::vector<float>& {
                return models.model(i);
            });
            TexturePool pool(rt, S, backend);
            std::vector<PoolSlot> slots = pool.allocate(N);
            BatchFusedInference bfi(rt, config, backend, opt);
            BfiPlan plan = bfi.plan(cache, masks, S, slots);
            BfiOptions all = opt;
            all.infer_all = true;
            BatchFusedInference bfi_all(rt, config, backend, all);
            BfiPlan plan_all = bfi_all.plan(cache, masks, S, slots);
            auto time = [&](BatchFusedInference& b, const BfiPlan& p, bool serial) {
                b.run(p, cache, pool, serial); // warm-up
                std::vector<double> t;
                for (int r = 0; r < repeats; ++r)
                    t.push_back(b.run(p, cache, pool, serial).seconds);
                return bench::median(t);
            };
            double tf = time(bfi, plan, false);
            double ts = time(bfi, plan, true);
            double ta = time(bfi_all, plan_all, false);
            double band = double(plan.band_texels), total = double(plan.total_texels);
            double gflops = band * flop_per_texel / tf / 1e9;
            std::printf("| %u | %.1f%% | %.3f | %.3f | %.2fx | %.1f | %.1f | %.0f%% | %.3f | %.2fx "
                        "| %.0f | %.0f |\n",
                        N, 100 * band / total, tf, ts, ts / tf, total / tf / 1e6, gflops,
                        100 * gflops / peak, ta, ta / tf, double(cache.bytes()) / (1 << 20),
                        double(pool.bytes()) / (1 << 20));
            std::fflush(stdout);
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_bfi: %s\n", e.what());
        return 1;
    }
}

// The real-time scene (the paper's Table 2): 500, 5,000 and 50,000 glyph instances in a
// 1920×1080 frame, on-screen sizes log-uniform in [8, 64] px with random rotations and depths.
// Prints the warm-up (BFI of the textures), frame times (median, min, max over the frames)
// and FPS, the binning vs shading split, pixels shaded per second and bytes moved — beside the
// device's measured limits (FMA peak, copy bandwidth), so each row says how far it is from them.
//
//   bench_render [--device D] [--frames 50] [--counts 500,5000,50000] [--min-size 8]
//                [--max-size 64] [--pack FILE.nocpack]
#include "bench_util.hpp"
#include "noc/inference/batch_fused_inference.hpp"
#include "noc/render/rasterizer.hpp"
#include "support/workloads.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

using namespace noc;

int main(int argc, char** argv) {
    bench::Options opt(argc, argv);
    std::string device = opt.get("--device"), counts = opt.get("--counts", "500,5000,50000");
    int frames = opt.get_int("--frames", 50, 1);
    float min_size = opt.get_float("--min-size", 8), max_size = opt.get_float("--max-size", 64);
    try {
        Runtime rt(device);
        PoolBackend pb = default_pool_backend(rt.info());
        FrameBackend fb = default_frame_backend(rt.info());
        // 62 glyph models (Arimo masks, seeded parameters): the warm-up infers them by BFI.
        const std::uint32_t T = 62;
        workload::BfiModels models = workload::bfi_models(rt, T);
        const ModelConfig& config = models.config;
        const int S = models.size;
        const std::vector<std::uint8_t>& masks = models.masks;
        CacheBuffer cache(rt, config, T, [&](std::uint32_t i) -> const std::vector<float>& {
            return models.model(i);
        });
        TexturePool pool(rt, S, pb);
        std::vector<PoolSlot> slots = pool.allocate(T);
        BatchFusedInference bfi(rt, config, pb, default_bfi_options(rt.info()));
        BfiPlan plan = bfi.plan(cache, masks, S, slots);
        bfi.run(plan, cache, pool); // program build and first launch
        double warm = bfi.run(plan, cache, pool).seconds;
        Rasterizer raster(rt, pb, fb);
        std::printf("real-time scene 1920x1080, sizes log-uniform %.0f-%.0f px, random rotations "
                    "and depths\n",
                    min_size, max_size);
        std::printf("device: %s (%s); pool %s, frame %s; %d frames per row\n",
                    rt.info().name.c_str(), rt.info().platform.c_str(), pool_backend_name(pb),
                    fb == FrameBackend::Image ? "image2d" : "buffer", frames);
        std::printf("warm-up: batch-fused inference of %u textures: %.2f ms\n", T, warm * 1e3);
        const double peak = bench::fma_peak_gflops(rt), bandwidth = bench::copy_bandwidth_gbs(rt);
        std::printf("device limits, measured here: FMA peak %.1f GFLOP/s (8 float16 chains per "
                    "work-item), copy bandwidth %.1f GB/s (read + write, 256 MiB arrays)\n\n",
                    peak, bandwidth);
        std::printf("| instances | frame ms (median) | min | max | FPS | binning | shading | "
                    "pairs | covered px | Mpx shaded/s | MB moved/frame | GB/s | %% of bandwidth | "
                    "GFLOP/s (est.) | %% of peak |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        std::stringstream ss(counts);
        std::string tok;
        while (std::getline(ss, tok, ',')) {
            SceneSettings s;
            s.instances = static_cast<std::uint32_t>(std::stoul(tok));
            s.min_size = min_size;
            s.max_size = max_size;
            Scene sc = generate_scene(s, T);
            raster.set_scene(sc, slots);
            raster.render(pool); // warm
            std::vector<double> ft, bin, shade;
            std::uint64_t pairs = 0;
            for (int f = 0; f < frames; ++f) {
                RasterTimings t = raster.render(pool);
                ft.push_back(t.total_s);
                bin.push_back(t.bin_s);
                shade.push_back(t.shade_s);
                pairs = t.pairs;
            }
            double covered = workload::raster_covered_pixels(sc);
            double fm = bench::median(ft), bm = bench::median(bin), sm = bench::median(shade);
            double bytes = workload::raster_bytes_per_frame(sc, pairs);
            double gbs = bytes / fm / 1e9,
                   gflops = covered * workload::kRasterFlopPerCoveredPixel / sm / 1e9;
            std::printf("| %u | %.2f | %.2f | %.2f | %.1f | %.0f%% | %.0f%% | %llu | %.1fM | %.0f "
                        "| %.0f | %.2f | %.1f%% | %.1f | %.1f%% |\n",
                        s.instances, fm * 1e3, bench::minimum(ft) * 1e3, bench::maximum(ft) * 1e3,
                        1 / fm, 100 * bm / (bm + sm), 100 * sm / (bm + sm),
                        static_cast<unsigned long long>(pairs), covered / 1e6,
                        1920.0 * 1080 / sm / 1e6, bytes / 1e6, gbs, 100 * gbs / bandwidth, gflops,
                        100 * gflops / peak);
            std::fflush(stdout);
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_render: %s\n", e.what());
        return 1;
    }
}

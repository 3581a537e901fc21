// The real-time scene (the paper's Table 2): 500, 5,000 and 50,000 glyph instances in a
// 1920×1080 frame, on-screen sizes log-uniform in [8, 64] px with random rotations and depths.
// Prints the warm-up (BFI of the textures), frame times (median, min, max over the frames)
// and FPS, the binning vs shading split, pixels shaded per second and bytes moved — beside the
// device's measured limits (FMA peak, copy bandwidth), so each row says how far it is from them.
// Then the same scenes drawn by the baselines (src/noc/baseline/): the NeRF-MLP runs its network
// at every covered pixel of every instance each frame, 2D Gaussian splatting splats every
// instance's Gaussians each frame; one row per method and count, the NOC's frame as the ratio's
// baseline. Last, style graphs (src/noc/style/) on the scene of --style-instances: the plain
// frame, one graph per node kind (that node on the glyph's fill) and the example styles
// (examples/styles/*.json), each with its FPS and its cost over the plain frame.
//
//   bench_render [--device D] [--frames 50] [--counts 500,5000,50000] [--min-size 8]
//                [--max-size 64] [--methods noc,nerf,gauss] [--baseline-frames 3]
//                [--style-instances 5000] [--style-frames 10] [--styles metal,neon,canvas]
#include "bench_util.hpp"
#include "noc/baseline/gaussian_reference.hpp"
#include "noc/baseline/gaussian_scene.hpp"
#include "noc/baseline/nerf_reference.hpp"
#include "noc/baseline/nerf_scene.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/inference/batch_fused_inference.hpp"
#include "noc/model/model_init.hpp"
#include "noc/render/rasterizer.hpp"
#include "noc/style/style_file.hpp"
#include "support/test_helpers.hpp"
#include "support/workloads.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <sstream>

using namespace noc;

namespace {

struct FrameStats {
    double median = 0, bin = 0, shade = 0;
};

// `frames` timed frames after one warm-up frame.
FrameStats time_frames(int frames, const std::function<RasterTimings()>& frame) {
    frame();
    std::vector<double> ft, bin, shade;
    for (int f = 0; f < frames; ++f) {
        RasterTimings t = frame();
        ft.push_back(t.total_s);
        bin.push_back(t.bin_s);
        shade.push_back(t.shade_s);
    }
    return {bench::median(ft), bench::median(bin), bench::median(shade)};
}

// The 62 Arimo glyphs' NeRF-MLP baselines at their initialisation (a frame's cost does not
// depend on the weights) with the glyphs' masks.
NerfModels nerf_models(const workload::BfiModels& m, std::uint32_t T) {
    NerfModels n;
    n.glyphs = T;
    n.size = m.size;
    n.masks.assign(m.masks.begin(), m.masks.begin() + std::ptrdiff_t(T) * m.size * m.size);
    for (std::uint32_t g = 0; g < T; ++g) {
        std::vector<float> p = nerf_init(n.config, glyph_seed(1, g));
        n.params.insert(n.params.end(), p.begin(), p.end());
    }
    return n;
}

// Their Gaussians as training starts them (means drawn by coverage, sizes from the covered area):
// the splat count and footprint of a fitted model. Coverage from the glyphs' outlines.
GaussianModels gauss_models(std::uint32_t T, int size) {
    GaussianModels g;
    g.glyphs = T;
    g.size = size;
    GaussianSettings gs;
    std::vector<PreparedGlyph> glyphs = test::dataset_glyphs("Arimo-Regular.ttf");
    for (std::uint32_t i = 0; i < T; ++i) {
        const int side = 128;
        std::vector<float> cover =
            coverage_reference(glyphs[i % glyphs.size()].shape, size, side, side, 16);
        std::vector<float> p = init_gaussians(g.config, gs, cover, side, size, glyph_seed(1, i));
        g.params.insert(g.params.end(), p.begin(), p.end());
    }
    return g;
}

StyleGraph single_node_graph(NodeKind kind) {
    StyleNode n;
    n.kind = kind;
    n.width = {3, StyleUnit::Pixels};
    n.shift[0] = n.shift[1] = {2, StyleUnit::Pixels};
    n.stops = {{0, {1, 0, 0, 1}}, {0.5f, {0, 1, 0, 1}}, {1, {0, 0, 1, 1}}};
    n.scale[0] = n.scale[1] = 4;
    StyleGraph g;
    g.name = node_kind_name(kind);
    if (kind == NodeKind::Image) {
        StyleImage im;
        im.name = "8x8 pattern";
        im.width = im.height = 8;
        for (int i = 0; i < 64; ++i)
            im.rgba.insert(im.rgba.end(), {float(i % 8) / 7, float(i / 8) / 7, 0.5f, 1});
        g.images.push_back(im);
        n.image = 0;
    }
    StyleLayer L;
    StyleNode fill;
    fill.kind = NodeKind::Fill;
    // Sources and modifiers act on the glyph's fill; a band replaces it.
    if (is_band(kind))
        L.nodes = {n};
    else if (is_fill_source(kind))
        L.nodes = {n, fill};
    else
        L.nodes = {fill, n};
    g.layers.push_back(L);
    return g;
}

// Frames of the plain renderer, of one node at a time and of the example styles, on one scene.
void style_rows(Rasterizer& raster, const TexturePool& pool, const std::vector<PoolSlot>& slots,
                const Scene& base, int frames, const std::string& styles) {
    std::printf("\nstyle graphs on %zu instances (%d frames a row; the generated program is built "
                "before the timed frames):\n",
                base.instances.size(), frames);
    std::printf("| graph | nodes | frame ms (median) | FPS | shading ms | cost over plain |\n"
                "|---|---|---|---|---|---|\n");
    Scene sc = base;
    raster.set_scene(sc, slots);
    const FrameStats plain = time_frames(frames, [&] { return raster.render(pool); });
    std::printf("| plain (no graph) | 0 | %.2f | %.1f | %.2f | - |\n", plain.median * 1e3,
                1 / plain.median, plain.shade * 1e3);
    auto row = [&](const StyleGraph& g) {
        std::size_t nodes = 0;
        for (const StyleLayer& L : g.layers)
            nodes += L.nodes.size();
        sc.styles = {g};
        raster.set_scene(sc, slots);
        const FrameStats f = time_frames(frames, [&] { return raster.render(pool); });
        std::printf("| %s | %zu | %.2f | %.1f | %.2f | %+.2f ms (%.2fx) |\n", g.name.c_str(), nodes,
                    f.median * 1e3, 1 / f.median, f.shade * 1e3, (f.median - plain.median) * 1e3,
                    f.median / plain.median);
        std::fflush(stdout);
    };
    for (int k = int(NodeKind::Solid); k <= int(NodeKind::Bevel); ++k)
        row(single_node_graph(NodeKind(k)));
    std::stringstream ss(styles);
    std::string name;
    while (std::getline(ss, name, ',')) {
        StyleGraph g = read_style_file(std::string(NOC_EXAMPLES_DIR) + "/styles/" + name + ".json");
        g.name = "examples/styles/" + name + ".json";
        row(g);
    }
    // The plain frame again: how much the machine drifted over the rows.
    sc.styles.clear();
    raster.set_scene(sc, slots);
    const FrameStats again = time_frames(frames, [&] { return raster.render(pool); });
    std::printf("| plain again (drift) | 0 | %.2f | %.1f | %.2f | %+.2f ms |\n", again.median * 1e3,
                1 / again.median, again.shade * 1e3, (again.median - plain.median) * 1e3);
}

} // namespace

int main(int argc, char** argv) {
    bench::Options opt(argc, argv);
    std::string device = opt.get("--device"), counts = opt.get("--counts", "500,5000,50000");
    std::string methods = opt.get("--methods", "noc,nerf,gauss");
    int frames = opt.get_int("--frames", 50, 1);
    int baseline_frames = opt.get_int("--baseline-frames", 3, 1);
    int style_instances = opt.get_int("--style-instances", 5000, 0);
    int style_frames = opt.get_int("--style-frames", 10, 1);
    std::string styles = opt.get("--styles", "metal,neon,canvas");
    float min_size = opt.get_float("--min-size", 8), max_size = opt.get_float("--max-size", 64);
    const bool with_nerf = methods.find("nerf") != std::string::npos,
               with_gauss = methods.find("gauss") != std::string::npos;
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
        // The classical row: the glyphs' exact 64×64 SDFs as the textures (the cache reference).
        TexturePool exact_pool(rt, S, pb);
        std::vector<PoolSlot> exact_slots = exact_pool.allocate(T);
        {
            std::vector<SdfGrid> exact =
                test::exact_grids(rt, test::dataset_glyphs("Arimo-Regular.ttf"), S);
            for (std::uint32_t i = 0; i < T; ++i)
                exact_pool.write(exact_slots[i], exact[i % exact.size()].sdf);
        }
        std::unique_ptr<NerfSceneRenderer> nerf;
        std::unique_ptr<GaussianSceneRenderer> gauss;
        NerfModels nm;
        GaussianModels gm;
        if (with_nerf) {
            nm = nerf_models(models, T);
            nerf = std::make_unique<NerfSceneRenderer>(rt, nm);
        }
        if (with_gauss) {
            gm = gauss_models(T, S);
            gauss = std::make_unique<GaussianSceneRenderer>(rt, gm);
        }
        std::string comparison;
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
            auto row = [&](const char* method, std::uint64_t params, const FrameStats& f) {
                char buf[512];
                std::snprintf(buf, sizeof buf,
                              "| %s | %llu | %u | %.2f | %.2f | %.0f%% | %.0f%% | %.1fM | %.1f | "
                              "%.2fx |\n",
                              method, static_cast<unsigned long long>(params), s.instances,
                              f.median * 1e3, 1 / f.median, 100 * f.bin / (f.bin + f.shade),
                              100 * f.shade / (f.bin + f.shade), covered / 1e6,
                              covered / f.shade / 1e6, f.median / fm);
                comparison += buf;
            };
            row("NOC", config.total_params(), {fm, bm, sm});
            raster.set_scene(sc, exact_slots);
            row("exact SDF 64x64", std::uint64_t(S) * S,
                time_frames(frames, [&] { return raster.render(exact_pool); }));
            if (nerf) {
                nerf->set_scene(sc);
                row("NeRF-MLP", nm.config.total_params(),
                    time_frames(baseline_frames, [&] { return nerf->render(); }));
            }
            if (gauss) {
                gauss->set_scene(sc);
                row("2D GS", gm.config.total_params(),
                    time_frames(baseline_frames, [&] { return gauss->render(); }));
            }
        }
        if (style_instances > 0) {
            SceneSettings s;
            s.instances = static_cast<std::uint32_t>(style_instances);
            s.min_size = min_size;
            s.max_size = max_size;
            Rasterizer styled(rt, pb, fb);
            style_rows(styled, pool, slots, generate_scene(s, T), style_frames, styles);
        }
        if (!comparison.empty()) {
            std::printf("\nthe methods on the same scenes (%d frames per neural baseline row): "
                        "the NOC samples its cached textures, the exact SDF row the same "
                        "rasterizer with exact 64x64 SDFs (4,096 floats a glyph), the NeRF-MLP "
                        "runs its network at every covered band pixel, 2D Gaussian splatting "
                        "blends every instance's Gaussians\n",
                        baseline_frames);
            std::printf("| method | parameters/glyph | instances | frame ms (median) | FPS | "
                        "binning | shading | covered px | Mpx covered/s (shading) | frame time "
                        "vs NOC |\n|---|---|---|---|---|---|---|---|---|---|\n%s",
                        comparison.c_str());
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_render: %s\n", e.what());
        return 1;
    }
}

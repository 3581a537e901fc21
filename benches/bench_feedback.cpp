// Edit-feedback throughput on the device: ms per feedback step (texel_forward on the edit grid,
// render, image loss, render backward, L_rec, texel_backward, Adam), steps/s, rendered Mpixels/s
// and network Mtexels/s (forward and backward) for 1, 62 and 500 glyphs at once, beside the
// training throughput of bench_train (62 glyphs, batch 16384) measured in the same run; then the
// frame form (a scene's frame back through the rasterizer to its 62 glyphs) at 500 and 5,000
// instances on a 1920x1080 frame, beside the forward frame of the same scene.
//
//   bench_feedback [--device D] [--grid 256] [--iterations N] [--repeats N] [--max-glyphs 500]
//                  [--max-instances 5000]
#include "bench_util.hpp"
#include "noc/feedback/glyph_edit.hpp"
#include "noc/feedback/scene_edit.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/render/rasterizer.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/trainer.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include <cmath>
#include <cstdio>
#include <string>

using namespace noc;

namespace {

// G untrained glyph models (all texels band) and a disc target per glyph: the cost of a step
// does not depend on what the models hold.
NocPack synthetic_pack(std::uint32_t G) {
    NocPack p;
    p.font_name = p.font_family = "synthetic";
    p.units_per_em = 1000;
    CacheBufferLayout layout(p.config, G);
    p.params.assign(layout.total_floats(), 0.0f);
    for (std::uint32_t g = 0; g < G; ++g) {
        PackGlyph pg;
        pg.codepoint = 0x4E00 + g;
        pg.glyph_index = g + 1;
        pg.fit_scale = 0.05;
        p.glyphs.push_back(pg);
        layout.scatter_model(g, test::random_model(p.config, 100 + g, 0.1), p.params);
    }
    p.masks.assign(std::size_t(G) * p.texture_size * p.texture_size, mask_byte(MaskState::Band));
    return p;
}

std::vector<float> disc(int R, double radius) {
    std::vector<float> t(std::size_t(R) * R);
    for (int y = 0; y < R; ++y)
        for (int x = 0; x < R; ++x)
            t[std::size_t(y) * R + x] = static_cast<float>(std::fmin(
                1.0,
                std::fmax(0.0, radius - std::hypot(x + 0.5 - R / 2.0, y + 0.5 - R / 2.0) + 0.5)));
    return t;
}

} // namespace

int main(int argc, char** argv) {
    bench::Options opt(argc, argv, {});
    const std::string device = opt.get("--device");
    const int grid = opt.get_int("--grid", 256, 8), iterations = opt.get_int("--iterations", 5, 1),
              repeats = opt.get_int("--repeats", 3, 1),
              max_glyphs = opt.get_int("--max-glyphs", 500, 1),
              max_instances = opt.get_int("--max-instances", 5000, 1);
    try {
        Runtime rt(device);
        std::printf("edit feedback throughput (cache mode), grid and frame %dx%d\n", grid, grid);
        std::printf("device: %s (%s); %d timed steps per run, median of %d runs\n\n",
                    rt.info().name.c_str(), rt.info().platform.c_str(), iterations, repeats);
        std::printf("| glyphs | ms/step | steps/s | Mpixels/s | network Mtexels/s |\n");
        std::printf("|--------|---------|---------|-----------|-------------------|\n");
        for (int G : {1, 62, 500}) {
            if (G > max_glyphs) continue;
            NocPack pack = synthetic_pack(static_cast<std::uint32_t>(G));
            std::vector<EditTarget> targets;
            for (int g = 0; g < G; ++g)
                targets.push_back({static_cast<std::uint32_t>(g), disc(grid, grid * 0.3), {}});
            EditSettings s;
            s.grid = s.render_size = grid;
            s.report_every = 1000000;
            s.iterations = 1; // warm-up: program builds
            NocPack warm = pack;
            edit_glyphs(rt, warm, targets, s);
            s.iterations = iterations;
            std::vector<double> per_step;
            for (int r = 0; r < repeats; ++r) {
                NocPack p = pack;
                per_step.push_back(edit_glyphs(rt, p, targets, s).seconds_per_step);
            }
            const double t = bench::median(per_step);
            const double px = double(G) * grid * grid;
            // The network runs on the edit grid and on the pack's grid (L_rec's anchor).
            const double texels = double(G) * (double(grid) * grid + 64.0 * 64.0);
            std::printf("| %6d | %7.1f | %7.2f | %9.2f | %17.2f |\n", G, t * 1e3, 1 / t,
                        px / t / 1e6, texels / t / 1e6);
            std::fflush(stdout);
        }
        // The trainer beside it: 62 glyphs of Arimo, batch 16384 (bench_train's main row).
        std::vector<PreparedGlyph> glyphs = test::dataset_glyphs("Arimo-Regular.ttf");
        std::vector<const PreparedShape*> shapes;
        std::vector<std::uint32_t> keys;
        for (const PreparedGlyph& g : glyphs)
            shapes.push_back(&g.shape), keys.push_back(g.outline.codepoint);
        TrainSettings ts;
        ts.batch = 16384;
        ts.report_every = 1000000;
        ts.iterations = 2;
        Trainer(rt, ModelConfig{}, ts).train(shapes, keys);
        ts.iterations = 10;
        std::vector<double> per_it;
        for (int r = 0; r < repeats; ++r)
            per_it.push_back(Trainer(rt, ModelConfig{}, ts).train(shapes, keys).seconds / 10);
        const double ti = bench::median(per_it);
        std::printf("\ntraining (bench_train's row): %zu glyphs, batch 16384: %.1f ms/iteration, "
                    "%.2f Msamples/s\n",
                    glyphs.size(), ti * 1e3, 16384.0 * double(glyphs.size()) / ti / 1e6);
        std::printf("a feedback step runs the network forward on every texel of the grid and "
                    "backward on those with gradient; a training sample is one forward and one "
                    "backward\n");

        // The frame form: 62 glyphs, a 1920x1080 frame, target = an all-black frame.
        std::printf("\nframe feedback (noc edit --scene, cache mode): 62 glyphs, 1920x1080\n\n");
        std::printf("| instances | ms/step | backward ms | forward frame ms | backward/forward | "
                    "Mpixels/s |\n");
        std::printf("|-----------|---------|-------------|------------------|------------------|"
                    "-----------|\n");
        const NocPack pack = synthetic_pack(62);
        for (int n : {500, 5000}) {
            if (n > max_instances) continue;
            SceneSettings ss;
            ss.instances = static_cast<std::uint32_t>(n);
            Scene sc = generate_scene(ss, 62);
            std::vector<std::uint32_t> target(std::size_t(sc.width) * sc.height, 0xFF000000u);
            EditSettings s;
            s.report_every = 1000000;
            s.lr = 1e-3;
            s.iterations = 1;
            NocPack warm = pack;
            edit_scene(rt, warm, sc, target, s);
            s.iterations = iterations;
            std::vector<double> step, back;
            for (int r = 0; r < repeats; ++r) {
                NocPack p = pack;
                SceneEditResult res = edit_scene(rt, p, sc, target, s);
                step.push_back(res.seconds_per_step);
                back.push_back(res.backward_seconds_per_step);
            }
            // The forward frame of the same scene, as noc scene draws it.
            PackTextures tex(rt, {&pack}, all_pack_glyphs({&pack}), 0, PoolBackend::Buffer);
            Rasterizer raster(rt, PoolBackend::Buffer, FrameBackend::Buffer);
            raster.set_scene(sc, tex.slots());
            raster.render(tex.pool());
            std::vector<double> fwd;
            for (int r = 0; r < repeats; ++r)
                fwd.push_back(raster.render(tex.pool()).total_s);
            const double t = bench::median(step), b = bench::median(back), f = bench::median(fwd);
            std::printf("| %9d | %7.1f | %11.1f | %16.1f | %16.1f | %9.2f |\n", n, t * 1e3, b * 1e3,
                        f * 1e3, b / f, double(sc.width) * sc.height / t / 1e6);
            std::fflush(stdout);
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_feedback: %s\n", e.what());
        return 1;
    }
}

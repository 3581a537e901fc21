// Bake throughput on a CJK font: glyphs/s of a whole bake (preparation, exact SDF grids and
// samples, training in the automatic groups, the pack in memory) of a 2,000-ideograph subset at a
// reduced iteration count, split into its phases, and the projection to the paper's 3,000
// iterations per glyph and to the whole font. Training time scales with the iterations; the rest
// is per glyph and does not, so the projection is fixed + train x (3000 / iterations).
//
//   bench_bake [--device D] [--font FILE] [--face N] [--glyphs 2000] [--iterations 20]
//              [--model auto|default|large]
// The default font is Noto Sans CJK (Debian's fonts-noto-cjk).
#include "bench_util.hpp"
#include "noc/model/training_memory.hpp"
#include "noc/pipeline/bake.hpp"
#include "support/workloads.hpp"

#include <cstdio>
#include <string>

using namespace noc;

int main(int argc, char** argv) {
    bench::Options opt(argc, argv);
    const std::string device = opt.get("--device");
    const std::string path =
        opt.get("--font", "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc");
    const int face = opt.get_int("--face", 0, 0);
    const int wanted = opt.get_int("--glyphs", 2000, 1);
    const int iterations = opt.get_int("--iterations", 20, 1);
    const std::string model = opt.get("--model", "auto");
    constexpr int kFullIterations = 3000;
    try {
        FontFace font(path, face);
        // The subset: the font's CJK unified ideographs from U+4E00 on, in code point order.
        std::vector<char32_t> chars;
        for (char32_t c = 0x4E00; c <= 0x9FFF && chars.size() < std::size_t(wanted); ++c)
            if (font.has_char(c)) chars.push_back(c);
        if (chars.size() < std::size_t(wanted))
            std::printf("note: %s maps only %zu ideographs of U+4E00-U+9FFF\n", font.stem().c_str(),
                        chars.size());
        if (chars.empty()) throw Error(ErrorKind::InvalidArgument, path + ": no CJK ideograph");
        Runtime rt(device);
        std::printf("bake throughput: %s, %zu ideographs from U+4E00, %d iterations, batch %d\n",
                    font.stem().c_str(), chars.size(), iterations, TrainSettings{}.batch);
        std::printf("device: %s (%s), %u compute units, %.0f MiB global memory\n",
                    rt.info().name.c_str(), rt.info().platform.c_str(), rt.info().compute_units,
                    double(rt.info().global_mem) / (1 << 20));
        const double peak = bench::fma_peak_gflops(rt);
        std::printf("measured limits: %.1f GFLOP/s FMA peak, %.1f GB/s copy\n\n", peak,
                    bench::copy_bandwidth_gbs(rt));
        std::fflush(stdout);

        const double t0 = bench::now_s();
        std::vector<PreparedGlyph> glyphs = prepare_glyphs(font, chars);
        const double prepare_s = bench::now_s() - t0;
        BakeOptions options;
        options.model = model == "large"     ? large_model()
                        : model == "default" ? ModelConfig{}
                                             : choose_model(glyphs);
        options.training.iterations = iterations;
        options.training.report_every = 1000000;
        options.measure_accuracy = false;
        options.embed_font = false;
        const std::uint32_t N = static_cast<std::uint32_t>(glyphs.size());
        const int group = bake_group_size(rt.info(), options, N);
        const TrainingMemory mem = training_memory(options.model, options.training);
        std::printf("model: %s\n", options.model.describe().c_str());
        std::printf(
            "groups of %d glyphs (%.1f MiB of training state per glyph, %.1f KiB model)\n\n", group,
            double(mem.device_bytes + mem.host_bytes) / (1 << 20), double(mem.model_bytes) / 1024);
        std::fflush(stdout);
        const double t1 = bench::now_s();
        const BakeResult b = bake(rt, font, glyphs, options);
        const double bake_s = bench::now_s() - t1;
        const double train_s = b.train_seconds;
        const double fixed_s = prepare_s + bake_s - train_s; // per glyph, whatever the iterations
        const double total_s = prepare_s + bake_s;
        const double gflops = double(iterations) * options.training.batch * N *
                              workload::train_flop_per_sample(options.model) / train_s / 1e9;

        std::printf("| phase | s | s/glyph | share |\n|---|---|---|---|\n");
        auto row = [&](const char* name, double s) {
            std::printf("| %s | %.1f | %.4f | %.0f%% |\n", name, s, s / N, 100 * s / total_s);
        };
        row("outlines prepared", prepare_s);
        row("grids, samples, uploads", bake_s - train_s);
        row("training", train_s);
        row("whole bake", total_s);
        std::printf(
            "\nglyphs/s at %d iterations: %.2f; training at %.1f GFLOP/s (%.0f%% of peak)\n",
            iterations, N / total_s, gflops, 100 * gflops / peak);
        const double full_per_glyph = (fixed_s + train_s * kFullIterations / iterations) / N;
        std::printf("projected at %d iterations: %.3f glyphs/s (%.2f s a glyph)\n\n",
                    kFullIterations, 1 / full_per_glyph, full_per_glyph);
        std::printf(
            "| glyphs | projected bake, one device | 64 shards (ideal split) |\n|---|---|---|\n");
        for (long n : {7000L, 20000L, font.glyph_count()}) {
            const double hours = static_cast<double>(n) * full_per_glyph / 3600;
            std::printf("| %ld%s | %.1f h | %.2f h |\n", n,
                        n == font.glyph_count() ? " (this font)" : "", hours, hours / 64);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_bake: %s\n", e.what());
        return 1;
    }
    return 0;
}

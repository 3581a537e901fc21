// Training throughput on the device: samples/s, ms per iteration and achieved GFLOP/s of the
// batched train step (+ Adam), for batch 4096 and 16384 and G = 1, 8 and 62 glyphs at once, in
// both launch shapes (model/train_shape.hpp: the tile shape, a work-item per gradient chunk; the
// work-group shape, a work-group per chunk) with the work-group shape's time against the tile
// shape's in the same run, and the projected wall time of a 62-glyph bake with the paper's settings
// (3000 iterations, batch 16384); --full-bake measures that bake instead of projecting it.
//
//   bench_train [--device D] [--iterations N] [--repeats N] [--shapes tile|work-group|both]
//               [--batches 4096,16384] [--glyph-counts 1,8,62] [--full-bake]
#include "bench_util.hpp"
#include "noc/model/trainer.hpp"
#include "noc/runtime/launch_params.hpp"
#include "noc/runtime/launch_report.hpp"
#include "support/test_helpers.hpp"
#include "support/workloads.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace noc;

int main(int argc, char** argv) {
    bench::Options opt(argc, argv, {"--full-bake"});
    std::string device = opt.get("--device");
    int iterations = opt.get_int("--iterations", 10, 1), repeats = opt.get_int("--repeats", 3, 1);
    bool full = opt.flag("--full-bake");
    const std::string shapes_opt = opt.get("--shapes", "both");
    std::vector<TrainShape> shape_list;
    if (shapes_opt == "tile" || shapes_opt == "both") shape_list.push_back(TrainShape::Tile);
    if (shapes_opt == "work-group" || shapes_opt == "both")
        shape_list.push_back(TrainShape::WorkGroup);
    // Comma-separated positive counts (the dry run of tools/noc-gpu-check asks for fewer).
    auto counts = [&](const char* name, const char* fallback, int most) {
        std::vector<int> v;
        std::string text = opt.get(name, fallback);
        for (std::size_t at = 0; at <= text.size();) {
            std::size_t comma = std::min(text.find(',', at), text.size());
            int n = std::atoi(text.substr(at, comma - at).c_str());
            if (n < 1 || n > most) {
                std::fprintf(stderr, "bench_train: %s takes counts in 1..%d, not '%s'\n", name,
                             most, text.c_str());
                std::exit(2);
            }
            v.push_back(n);
            at = comma + 1;
        }
        return v;
    };
    const std::vector<int> batches = counts("--batches", "4096,16384", 1 << 20);
    const std::vector<int> glyph_counts = counts("--glyph-counts", "1,8,62", 62);
    if (shape_list.empty()) {
        std::fprintf(stderr, "bench_train: --shapes is tile, work-group or both, not '%s'\n",
                     shapes_opt.c_str());
        return 2;
    }
    try {
        std::vector<PreparedGlyph> glyphs = test::dataset_glyphs("Arimo-Regular.ttf");
        Runtime rt(device);
        ModelConfig config;
        double fps = workload::train_flop_per_sample(config);
        std::printf("training throughput, model: %s\n", config.describe().c_str());
        std::printf("device: %s (%s); %d timed iterations per run, median of %d runs\n\n",
                    rt.info().name.c_str(), rt.info().platform.c_str(), iterations, repeats);
        const double peak = bench::fma_peak_gflops(rt);
        std::printf("device limit: %.1f GFLOP/s FMA peak (measured in this run)\n", peak);
        std::printf("launch table's shape on this device: %s\n\n",
                    train_shape_name(launch_params(rt.info()).train_work_groups
                                         ? TrainShape::WorkGroup
                                         : TrainShape::Tile));
        std::printf("| batch | G  | shape      | ms/iteration | Msamples/s | GFLOP/s | of peak | "
                    "vs G=%-2d | vs tile |\n",
                    glyph_counts.front());
        std::printf("|-------|----|------------|--------------|------------|---------|---------|"
                    "---------|---------|\n");
        double ms_62_16k = 0;
        for (int batch : batches) {
            double base[2] = {0, 0}; // per shape: the first glyph count
            for (int G : glyph_counts) {
                std::vector<const PreparedShape*> shapes;
                std::vector<std::uint32_t> keys;
                for (int g = 0; g < G; ++g) {
                    shapes.push_back(&glyphs[static_cast<std::size_t>(g)].shape);
                    keys.push_back(glyphs[static_cast<std::size_t>(g)].outline.codepoint);
                }
                TrainSettings s;
                s.batch = batch;
                s.report_every = 1000000;
                double tile_t = 0;
                for (TrainShape shape : shape_list) {
                    auto run = [&](int its) {
                        s.iterations = its;
                        Trainer tr(rt, config, s);
                        tr.set_shape(shape);
                        return tr.train(shapes, keys);
                    };
                    run(2); // warm-up: program build, first launches
                    std::vector<double> per_it;
                    for (int r = 0; r < repeats; ++r)
                        per_it.push_back(run(iterations).seconds / iterations);
                    double t = bench::median(per_it);
                    double sps = double(batch) * G / t;
                    const int si = shape == TrainShape::Tile ? 0 : 1;
                    if (G == glyph_counts.front()) base[si] = sps;
                    if (shape == TrainShape::Tile) {
                        tile_t = t;
                        if (G == 62 && batch == 16384) ms_62_16k = t * 1e3;
                    }
                    char vs_tile[16] = "      -";
                    if (tile_t > 0) std::snprintf(vs_tile, sizeof vs_tile, "%6.2fx", tile_t / t);
                    std::printf(
                        "| %5d | %2d | %-10s | %12.2f | %10.3f | %7.1f | %6.1f%% | %6.2fx | %s |\n",
                        batch, G, train_shape_name(shape), t * 1e3, sps / 1e6, sps * fps / 1e9,
                        100 * sps * fps / 1e9 / peak, sps / base[si], vs_tile);
                    std::fflush(stdout);
                }
            }
        }
        // Where a step's time goes: one more run of the last row's size per shape, with the
        // launch layer recording every launch (runtime/launch_report.hpp).
        if (!batches.empty() && !glyph_counts.empty()) {
            const int batch = batches.back(), G = glyph_counts.back();
            std::vector<const PreparedShape*> shapes;
            std::vector<std::uint32_t> keys;
            for (int g = 0; g < G; ++g) {
                shapes.push_back(&glyphs[static_cast<std::size_t>(g)].shape);
                keys.push_back(glyphs[static_cast<std::size_t>(g)].outline.codepoint);
            }
            for (TrainShape shape : shape_list) {
                TrainSettings s;
                s.batch = batch;
                s.report_every = 1000000;
                s.iterations = iterations;
                Trainer tr(rt, config, s);
                tr.set_shape(shape);
                rt.clear_launch_times();
                rt.record_launch_times(true);
                tr.train(shapes, keys);
                rt.record_launch_times(false);
                std::printf("\nkernel time, %s shape, batch %d, G = %d, %d iterations:\n%s",
                            train_shape_name(shape), batch, G, iterations,
                            launch_time_table(rt.launch_times()).c_str());
                rt.clear_launch_times();
            }
        }
        std::printf("\nFLOPs per sample (forward + backward): %.0f\n", fps);
        if (ms_62_16k > 0)
            std::printf("projected 62-glyph bake, 3000 iterations at batch 16384, all 62 at once, "
                        "tile shape: %.1f min (training loop only)\n",
                        ms_62_16k * 3000 / 60000);
        if (full) {
            std::vector<const PreparedShape*> shapes;
            std::vector<std::uint32_t> keys;
            for (const PreparedGlyph& g : glyphs) {
                shapes.push_back(&g.shape);
                keys.push_back(g.outline.codepoint);
            }
            TrainSettings s;
            s.report_every = 1000000;
            double a = bench::now_s();
            TrainResult r = Trainer(rt, config, s).train(shapes, keys);
            std::printf("measured 62-glyph bake: %.1f min wall (%.1f min training loop)\n",
                        (bench::now_s() - a) / 60, r.seconds / 60);
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_train: %s\n", e.what());
        return 1;
    }
}

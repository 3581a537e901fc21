// Exact-SDF throughput: every A-Z a-z 0-9 glyph of the five data-set fonts at 64×64 texel
// centres, on the OpenCL device (one launch for all glyphs) and with the C++ double-precision
// reference on one thread.
//
//   bench_sdf [--device D] [--runs N] [--reference-runs N]
#include "bench_util.hpp"
#include "noc/sdf/sdf_sampler.hpp"
#include "support/test_helpers.hpp"

#include <cstdio>
#include <cstring>
#include <string>

using namespace noc;

int main(int argc, char** argv) {
    bench::Options opt(argc, argv);
    std::string device = opt.get("--device");
    int runs = opt.get_int("--runs", 7, 1), ref_runs = opt.get_int("--reference-runs", 1, 1);
    try {
        std::vector<PreparedGlyph> glyphs;
        double t0 = bench::now_s();
        for (const std::string& f : test::dataset_fonts()) {
            std::vector<PreparedGlyph> g = test::dataset_glyphs(f);
            glyphs.insert(glyphs.end(), g.begin(), g.end());
        }
        double prep_s = bench::now_s() - t0;
        std::size_t segments = 0;
        std::vector<const PreparedShape*> shapes;
        for (const PreparedGlyph& g : glyphs) {
            shapes.push_back(&g.shape);
            segments += g.shape.segments.size();
        }
        const int size = 64;
        double texels = double(glyphs.size()) * size * size;

        Runtime rt(device);
        SdfSampler sampler(rt);
        DeviceShapes dev = sampler.upload(shapes);
        sampler.sample_grids(dev, size); // warm-up: program build, first launch
        std::vector<double> dev_s;
        for (int r = 0; r < runs; ++r) {
            double a = bench::now_s();
            sampler.sample_grids(dev, size);
            dev_s.push_back(bench::now_s() - a);
        }
        std::vector<double> ref_s;
        for (int r = 0; r < ref_runs; ++r) {
            double a = bench::now_s();
            for (const PreparedGlyph& g : glyphs)
                reference_sdf_grid(g.shape, size, kDefaultSpread);
            ref_s.push_back(bench::now_s() - a);
        }
        double dm = bench::median(dev_s), rm = bench::median(ref_s);
        std::printf("exact SDF: %zu glyphs (5 fonts x 62), %dx%d texel centres, %zu segments "
                    "(%.1f per glyph)\n",
                    glyphs.size(), size, size, segments, double(segments) / double(glyphs.size()));
        std::printf("host outline preparation (load, fit, split, classify): %.3f s\n", prep_s);
        std::printf("device: %s (%s)\n\n", rt.info().name.c_str(), rt.info().platform.c_str());
        std::printf("| path                         | runs | median s | min s   | max s   | "
                    "Mtexel/s | vs reference |\n");
        std::printf("|------------------------------|------|----------|---------|---------|"
                    "----------|--------------|\n");
        std::printf("| OpenCL sdf_grid (one launch) | %4d | %8.4f | %7.4f | %7.4f | %8.2f | "
                    "%11.1fx |\n",
                    runs, dm, bench::minimum(dev_s), bench::maximum(dev_s), texels / dm / 1e6,
                    rm / dm);
        std::printf("| C++ reference, 1 thread      | %4d | %8.4f | %7.4f | %7.4f | %8.2f | "
                    "%11.1fx |\n",
                    ref_runs, rm, bench::minimum(ref_s), bench::maximum(ref_s), texels / rm / 1e6,
                    1.0);
        std::printf("\n(device times include the read-back of d, sdf and mask)\n");
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_sdf: %s\n", e.what());
        return 1;
    }
}

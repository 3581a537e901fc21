// Shape preprocessing (geometry/shape_preprocess.hpp) against the complexity of the outline:
// self-intersecting polygons of n points (seeded random points on a circle in random order, so
// crossings grow as n^2, the hostile case) and, for scale, the data set's glyphs. Prints pieces,
// crossings and the median time, or the "glyph too complex" refusal and how fast it came.
//
//   bench_preprocess [--points 50,100,200,301,500,1001,5001] [--runs 3]
#include "bench_util.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/random.hpp"
#include "support/test_helpers.hpp"
#include "support/workloads.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

using namespace noc;

int main(int argc, char** argv) {
    bench::Options opt(argc, argv);
    std::string list = opt.get("--points", "50,100,200,301,500,1001,5001");
    int runs = opt.get_int("--runs", 3, 1);
    PrepareOptions limits;
    std::printf("shape preprocessing (one thread); limits: %zu segments, %zu pieces, %zu split "
                "points where contours cross\n\n",
                limits.max_segments, limits.max_pieces, limits.max_crossings);
    std::printf("| outline | segments | pieces after splitting | visible | median ms | result |\n");
    std::printf("|---|---|---|---|---|---|\n");
    std::stringstream ss(list);
    std::string tok;
    while (std::getline(ss, tok, ',')) {
        int n = std::stoi(tok);
        Shape s = workload::crossing_polygon(n, 7);
        std::vector<double> t;
        std::string result = "prepared";
        PreparedShape p;
        for (int r = 0; r < runs; ++r) {
            double a = bench::now_s();
            try {
                p = prepare_shape(s);
            } catch (const Error& e) {
                result = e.what();
            }
            t.push_back(bench::now_s() - a);
        }
        bool ok = result == "prepared";
        std::printf("| self-intersecting polygon, %d points | %d | %s | %s | %.1f | %s |\n", n, n,
                    ok ? std::to_string(p.segments.size()).c_str() : "-",
                    ok ? std::to_string(p.visible_count()).c_str() : "-", bench::median(t) * 1e3,
                    result.c_str());
        std::fflush(stdout);
    }
    // The data set, for scale: every glyph of the five fonts.
    for (const std::string& f : test::dataset_fonts()) {
        std::vector<double> t;
        std::size_t segs = 0, pieces = 0;
        FontFace font(test::font_path(f));
        for (char32_t c : test::dataset_chars()) {
            GlyphOutline o = font.load_char(c);
            GlyphFit fit = fit_glyph(o.bounds);
            Shape shape = transform_shape(o.shape, fit);
            double a = bench::now_s();
            PreparedShape p = prepare_shape(shape);
            t.push_back(bench::now_s() - a);
            segs = std::max(segs, shape.segment_count());
            pieces = std::max(pieces, p.segments.size());
        }
        std::printf("| %s, 62 glyphs (largest) | %zu | %zu | | %.2f (max %.2f) | prepared |\n",
                    f.c_str(), segs, pieces, bench::median(t) * 1e3, bench::maximum(t) * 1e3);
    }
    return 0;
}

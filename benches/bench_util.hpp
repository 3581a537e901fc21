#pragma once
// Small helpers shared by the benchmarks: wall-clock timing and medians.
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "noc/prepared_glyph.hpp"
#include "noc/sdf_sampler.hpp"

namespace noc::bench {

inline double now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double median(std::vector<double> v);
double minimum(const std::vector<double>& v);
double maximum(const std::vector<double>& v);

// A-Z a-z 0-9 of one data-set font (a file name in fonts/), prepared for the SDF kernels.
std::vector<PreparedGlyph> dataset_glyphs(const std::string& font_file);
// Their exact size×size grids (masks, targets), one launch.
std::vector<SdfGrid> exact_grids(Runtime& rt, const std::vector<PreparedGlyph>& glyphs, int size);

} // namespace noc::bench

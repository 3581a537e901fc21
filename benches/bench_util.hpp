#pragma once
// Small helpers shared by the benchmarks: wall-clock timing and medians.
#include <algorithm>
#include <chrono>
#include <vector>

namespace noc::bench {

inline double now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double median(std::vector<double> v);
double minimum(const std::vector<double>& v);
double maximum(const std::vector<double>& v);

} // namespace noc::bench

#pragma once
// Small helpers shared by the benchmarks: wall-clock timing and medians.
#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "noc/runtime/runtime.hpp"

namespace noc::bench {

inline double now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// A benchmark's command line: "--name value" pairs and the bare flags named in `flags`;
// anything else is ignored.
class Options {
  public:
    Options(int argc, char** argv, const std::set<std::string>& flags = {});
    std::string get(const std::string& name, const std::string& fallback = {}) const;
    int get_int(const std::string& name, int fallback, int min) const; // at least min
    float get_float(const std::string& name, float fallback) const;
    bool flag(const std::string& name) const { return flags_.count(name) != 0; }

  private:
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
};

double median(std::vector<double> v);
double minimum(const std::vector<double>& v);
double maximum(const std::vector<double>& v);

// The device's measured limits (benches/kernels/device_limits.cl): FMA throughput with 8
// independent float16 chains per work-item, and streaming copy bandwidth (bytes read + written per
// second) over arrays of `mib` MiB each. Medians of a few launches after a warm-up.
double fma_peak_gflops(Runtime& rt);
double copy_bandwidth_gbs(Runtime& rt, std::size_t mib = 256);

} // namespace noc::bench

#include "bench_util.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/launch.hpp"

namespace noc::bench {

Options::Options(int argc, char** argv, const std::set<std::string>& flags) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (flags.count(a))
            flags_.insert(a);
        else if (a.rfind("--", 0) == 0 && i + 1 < argc)
            values_[a] = argv[++i];
    }
}
std::string Options::get(const std::string& name, const std::string& fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
}
int Options::get_int(const std::string& name, int fallback, int min) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : std::max(min, std::atoi(it->second.c_str()));
}
float Options::get_float(const std::string& name, float fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : std::stof(it->second);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double minimum(const std::vector<double>& v) {
    return v.empty() ? 0 : *std::min_element(v.begin(), v.end());
}
double maximum(const std::vector<double>& v) {
    return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
}

KernelSourceSet bench_kernel_sources();

namespace {
// Median seconds of `runs` launches of `launch` after one warm-up launch.
template <typename F> double median_launch_s(Runtime& rt, F&& launch, int runs) {
    std::vector<double> t;
    for (int r = 0; r <= runs; ++r) {
        double a = now_s();
        launch();
        finish(rt, "a device-limit measurement");
        if (r > 0) t.push_back(now_s() - a);
    }
    return median(t);
}

Kernel limit_kernel(Runtime& rt, const char* name) {
    KernelSourceSet set = bench_kernel_sources();
    cl::Program p = build_program(rt, {}, {}, {{"device_limits.cl", set.find("device_limits.cl")}});
    return Kernel(rt, p, name);
}
} // namespace

double fma_peak_gflops(Runtime& rt) {
    Kernel k = limit_kernel(rt, "peak_fma");
    const std::size_t items = 4096;
    const cl_uint iters = 20000;
    cl::Buffer out = device_buffer(rt, items * 4, "the FMA benchmark's output");
    double s = median_launch_s(
        rt, [&] { k.launch(cl::NDRange(items), cl::NDRange(16), iters, 0.999f, 1e-3f, out); }, 3);
    return double(items) * iters * 256 / s / 1e9;
}

double copy_bandwidth_gbs(Runtime& rt, std::size_t mib) {
    Kernel k = limit_kernel(rt, "copy_stream");
    const std::size_t bytes = mib << 20, items = bytes / 64;
    cl::Buffer src = device_buffer(rt, bytes, "the copy benchmark's input"),
               dst = device_buffer(rt, bytes, "the copy benchmark's output");
    fill_zero(rt, src, bytes, "the copy benchmark's input");
    double s = median_launch_s(
        rt, [&] { k.launch(cl::NDRange(items), cl::NDRange(64), src, dst); }, 4);
    return 2.0 * double(bytes) / s / 1e9;
}

} // namespace noc::bench

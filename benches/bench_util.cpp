#include "bench_util.hpp"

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

namespace {
// Median seconds of `runs` launches of k after one warm-up launch.
double median_launch_s(Runtime& rt, cl::Kernel& k, std::size_t global, std::size_t local,
                       int runs) {
    std::vector<double> t;
    for (int r = 0; r <= runs; ++r) {
        double a = now_s();
        rt.queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global), cl::NDRange(local));
        rt.queue().finish();
        if (r > 0) t.push_back(now_s() - a);
    }
    return median(t);
}
} // namespace

double fma_peak_gflops(Runtime& rt) {
    cl::Kernel k = rt.kernel({"device_limits.cl"}, "peak_fma");
    const std::size_t items = 4096;
    const cl_uint iters = 20000;
    cl::Buffer out(rt.context(), CL_MEM_WRITE_ONLY, items * 4);
    k.setArg(0, iters);
    k.setArg(1, 0.999f);
    k.setArg(2, 1e-3f);
    k.setArg(3, out);
    return double(items) * iters * 256 / median_launch_s(rt, k, items, 16, 3) / 1e9;
}

double copy_bandwidth_gbs(Runtime& rt, std::size_t mib) {
    cl::Kernel k = rt.kernel({"device_limits.cl"}, "copy_stream");
    const std::size_t bytes = mib << 20, items = bytes / 64;
    cl::Buffer src(rt.context(), CL_MEM_READ_WRITE, bytes),
        dst(rt.context(), CL_MEM_READ_WRITE, bytes);
    rt.queue().enqueueFillBuffer(src, 1.0f, 0, bytes);
    k.setArg(0, src);
    k.setArg(1, dst);
    return 2.0 * double(bytes) / median_launch_s(rt, k, items, 64, 4) / 1e9;
}

std::vector<PreparedGlyph> dataset_glyphs(const std::string& font_file) {
    FontFace font(std::string(NOC_FONT_DIR) + "/" + font_file);
    std::vector<PreparedGlyph> glyphs;
    for (char32_t c : {U'A', U'a', U'0'})
        for (char32_t x = c; x < c + (c == U'0' ? 10 : 26); ++x)
            glyphs.push_back(prepare_glyph(font, x));
    return glyphs;
}

std::vector<SdfGrid> exact_grids(Runtime& rt, const std::vector<PreparedGlyph>& glyphs, int size) {
    std::vector<const PreparedShape*> shapes;
    for (const PreparedGlyph& g : glyphs)
        shapes.push_back(&g.shape);
    SdfSampler sampler(rt);
    return sampler.sample_grids(sampler.upload(shapes), size);
}

} // namespace noc::bench

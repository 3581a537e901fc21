#include "bench_util.hpp"

namespace noc::bench {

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
    for (const PreparedGlyph& g : glyphs) shapes.push_back(&g.shape);
    SdfSampler sampler(rt);
    return sampler.sample_grids(sampler.upload(shapes), size);
}

} // namespace noc::bench

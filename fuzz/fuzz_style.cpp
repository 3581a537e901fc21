// libFuzzer target: a style file's text either parses into a valid graph or raises noc::Error,
// and every graph that parses compiles into OpenCL C source and a C++ twin pixel without a
// crash (the rasterizer's inputs are what this accepts).
#include "noc/runtime/errors.hpp"
#include "noc/style/style_codegen.hpp"
#include "noc/style/style_file.hpp"
#include "noc/style/style_reference.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 65536) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    noc::StyleGraph g;
    try {
        // Images resolve in a folder with none: an image node is an error, never a file read.
        g = noc::parse_style(text, "fuzz.json", "/nonexistent-noc-fuzz-dir");
    } catch (const noc::Error&) {
        return 0;
    }
    g.validate(); // a parsed graph is valid: this must not throw
    if (g.empty()) return 0;
    if (noc::style_program_source({g}, 4).empty()) std::abort();
    const float color[4] = {1, 0.5f, 0.25f, 1};
    noc::StylePixel p;
    p.u = 0.4, p.v = 0.6, p.px = 100, p.py = 50, p.kpx = 1.5, p.fill_opacity = 0.7;
    p.color = color;
    p.sdf = [](double u, double v) { return 0.5 + 0.3 * std::sin(7 * u) * std::cos(5 * v); };
    double acc[4];
    noc::style_reference(g, p, acc);
    for (double c : acc)
        if (!(c >= -1e-9 && c <= 1 + 1e-9)) std::abort(); // premultiplied RGBA stays in [0, 1]
    return 0;
}

#pragma once
// Style graphs compiled into OpenCL C for the tiled rasterizer (kernels/render/rasterizer.cl,
// built with NOC_STYLED=1): one function per shading shape that draws instance `style`'s layers
// into premultiplied RGBA, so a frame pays only for the nodes its graphs hold. The nodes' numbers
// (colours, stops, lengths, transforms, lighting, opacities; not seeds and a bevel's shininess)
// are read from the data buffer after the images, so the text depends only on the graphs' shape:
// the program cache keys on it, and graphs that differ only in their numbers (an editor's slider,
// noc studio) share one build. Twin: style_reference.hpp; the math both share: style_math.hpp.
#include "noc/export/noc_base_export.h"
#include "noc/style/style_graph.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace noc {

// The source that defines noc_style_pixel and noc_style_span (the prototypes in rasterizer.cl)
// for `styles` (instance style s draws styles[s]; higher indices draw styles.back()). Throws what
// StyleGraph::validate throws.
// `margin`: the textures' empty border in texels, the farthest a shadow moves the glyph.
NOC_BASE_EXPORT std::string style_program_source(const std::vector<StyleGraph>& styles,
                                                 double margin);

// The floats the generated code reads from its data buffer: every graph's images, RGBA, in the
// order style_program_source numbers them, then every graph's numbers (at least one float).
NOC_BASE_EXPORT std::vector<float> style_program_data(const std::vector<StyleGraph>& styles);

// Bytes of image data a set of graphs holds, bounded before anything is uploaded.
constexpr std::size_t kMaxStyleDataBytes = std::size_t(256) << 20;

// What a set of graphs costs the OpenCL compiler: the bytes of their generated code (both
// shading shapes) and the SDF samples it holds. Each sample inlines the pool's gather, and
// those drive the build's time and memory, faster than linearly in one function: on PoCL
// (2 shared cores) 16 bevels (128 samples) built in 5 s, 64 (512) in 14 s, 512 (4096) not in
// 600 s; 512 drop shadows (1,024 samples, 0.5 MB) in 36 s; 512 noise fills (6 MB, none) in 17 s.
struct NOC_BASE_EXPORT StyleCodeSize {
    std::size_t bytes = 0;
    std::size_t samples = 0;
    // The budget's measure: the bytes with each sample counted as kStyleSampleBytes more.
    std::size_t cost() const;
};
constexpr std::size_t kStyleSampleBytes = std::size_t(8) << 10;
// At most this cost per program (one graph, or a scene's set): under about 14 s of build there
// (a little under 512 samples, or 4 MiB of sample-free code).
constexpr std::size_t kMaxStyleCodeCost = std::size_t(4) << 20;

// The generated code's size for `styles`, counted graph by graph; stops, with the cost past the
// bound, as soon as the bound is passed, so a set too large is never generated whole.
NOC_BASE_EXPORT StyleCodeSize style_code_size(const std::vector<StyleGraph>& styles,
                                              double margin = 0);

// Throws InvalidArgument naming `what` ("x.json", "the 8 style graphs") when `styles` would
// generate code past kMaxStyleCodeCost: refused in milliseconds instead of a build of minutes.
NOC_BASE_EXPORT void check_style_code_size(const std::vector<StyleGraph>& styles,
                                           const std::string& what);
// One graph (a style file as it is read), without copying its images.
NOC_BASE_EXPORT void check_style_code_size(const StyleGraph& style, const std::string& what);

} // namespace noc

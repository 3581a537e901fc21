#pragma once
// Style graphs compiled into OpenCL C for the tiled rasterizer (kernels/render/rasterizer.cl,
// built with NOC_STYLED=1): one function per shading shape that draws instance `style`'s layers
// into premultiplied RGBA, with every node's numbers as literals, so a frame pays only for the
// nodes its graphs hold. The program cache keys on the text, so each set of graphs builds once
// per runtime. Twin: style_reference.hpp; the math both share: style_math.hpp.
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
// order style_program_source numbers them (at least one float).
NOC_BASE_EXPORT std::vector<float> style_program_data(const std::vector<StyleGraph>& styles);

// Bytes of image data a set of graphs holds, bounded before anything is uploaded.
constexpr std::size_t kMaxStyleDataBytes = std::size_t(256) << 20;

} // namespace noc

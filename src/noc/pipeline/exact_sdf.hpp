#pragma once
// Exact SDF textures of a font's characters, computed on the device in one launch: what
// `noc sdf` writes, for programs (the C API, the Python module).
#include "noc/export/noc_api_export.h"
#include "noc/font/font_face.hpp"
#include "noc/font/prepared_glyph.hpp"
#include "noc/runtime/runtime.hpp"

#include <cstddef>
#include <vector>

namespace noc {

// Sizes exact_sdf accepts (noc sdf's --size), and the most textures' bytes it returns.
constexpr int kMinExactSdfSize = 16, kMaxExactSdfSize = 1024;
constexpr std::size_t kMaxExactSdfBytes = std::size_t(2) << 30;

// chars.size() textures of size × size normalised SDF, texture after texture, top row first.
// Throws InvalidArgument for a size or character count out of bounds and MissingGlyph (naming
// the character) for one the font lacks, before any device work.
NOC_API_EXPORT std::vector<float> exact_sdf(Runtime& runtime, const FontFace& font,
                                            const std::vector<char32_t>& chars, int size);
// The same for glyphs already prepared at `size` (font/prepared_glyph.hpp), glyph after glyph.
NOC_API_EXPORT std::vector<float> exact_sdf(Runtime& runtime,
                                            const std::vector<PreparedGlyph>& glyphs, int size);

// A size × size SDF texture (top row first) alpha-tested and blended as the evaluation renders
// it (render/render_reference.hpp's defaults), into width × height floats, top row first: what
// `noc sdf --render` writes beside the exact coverage (geometry/coverage_reference.hpp).
NOC_API_EXPORT std::vector<float> alpha_tested_render(Runtime& runtime,
                                                      const std::vector<float>& sdf, int size,
                                                      int width, int height);

} // namespace noc

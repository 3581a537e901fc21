#pragma once
// Exact SDF textures of a font's characters, computed on the device in one launch: what
// `noc sdf` writes, for programs (the C API, the Python module).
#include "noc/export/noc_api_export.h"
#include "noc/font/font_face.hpp"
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

} // namespace noc

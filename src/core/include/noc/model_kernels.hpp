#pragma once
// The OpenCL program of the NOC model (kernels/noc_model.cl with the training, inference and
// test kernels), built once per runtime and configuration with the configuration as defines.
#include "noc/cache_buffer_layout.hpp"
#include "noc/cl_runtime.hpp"

#include <vector>

namespace noc {

constexpr int kModelTile = 4;   // samples per work-item step (independent FMA chains)
constexpr int kTrainChunks = 8; // gradient partials per glyph, reduced in a fixed order

cl::Program model_program(Runtime& runtime, const ModelConfig& config);

// Infers every glyph's S×S texture (top row first) from parameters in the CBL `layout` (one
// launch for all glyphs): band texels from the network, interior 1, exterior 0.
// masks: glyphs × S × S MaskState bytes.
std::vector<float> infer_textures(Runtime& runtime, const CacheBufferLayout& layout,
                                  const std::vector<float>& params,
                                  const std::vector<std::uint8_t>& masks, int size);

} // namespace noc

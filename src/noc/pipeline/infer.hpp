#pragma once
// A pack's textures on the host: every glyph inferred by batch-fused inference at the pack's
// texture size or any other (coarse to fine). What `noc infer` writes.
#include "noc/export/noc_api_export.h"
#include "noc/inference/pool_backend.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/runtime.hpp"

#include <cstddef>
#include <vector>

namespace noc {

struct NOC_API_EXPORT InferredTextures {
    int size = 0;
    std::size_t count = 0;
    std::vector<float> texels; // count × size² floats, texture after texture, top row first
    const float* texture(std::size_t i) const {
        return texels.data() + i * std::size_t(size) * size;
    }
};

// Sizes noc::infer accepts besides 0 (the pack's size): any N in kMinInferSize..kMaxInferSize,
// powers of two or not, as long as the textures (glyphs × N² floats, held on the device and
// read back) stay within kMaxInferBytes.
constexpr int kMinInferSize = 8, kMaxInferSize = 2048;
constexpr std::size_t kMaxInferBytes = std::size_t(2) << 30;
// Throws InvalidArgument with the bound that `size` breaks, before any work.
NOC_API_EXPORT void check_infer_size(const NocPack& pack, int size);

// size 0: the pack's texture size. The pool backend defaults to the device's.
NOC_API_EXPORT InferredTextures infer(Runtime& runtime, const NocPack& pack, int size = 0);
NOC_API_EXPORT InferredTextures infer(Runtime& runtime, const NocPack& pack, int size,
                                      PoolBackend backend);

} // namespace noc

#pragma once
// The cache buffer layout (CBL, docs/design.md "Cache buffer layout"): a group of N models stored
// component by component — grid level 0 of all models, level 1, ..., then layer 1 (weights and
// biases) of all models, layer 2, layer 3. Inside a component, model m's block starts at offset + m
// * stride, the stride being the component's size rounded up to 256 bytes. The directory (component
// offsets, strides, count) describes the whole buffer, so it is uploaded in one transfer and
// indexed without per-model pointers. All offsets and strides are in floats (4 bytes).
#include "noc/export/noc_base_export.h"
#include "noc/model/model_config.hpp"

#include <cstdint>
#include <vector>

namespace noc {

constexpr std::uint32_t kCblAlignBytes = 256;

struct NOC_BASE_EXPORT CblComponent {
    std::uint64_t offset = 0; // floats from the start of the buffer
    std::uint32_t size = 0;   // floats used by one model
    std::uint32_t stride = 0; // floats between two models' blocks (multiple of 64)
};

class NOC_BASE_EXPORT CacheBufferLayout {
  public:
    CacheBufferLayout() = default;
    CacheBufferLayout(const ModelConfig& config, std::uint32_t models);

    const ModelConfig& config() const { return config_; }
    std::uint32_t models() const { return models_; }
    // levels grid components, then layer_count layer components
    const std::vector<CblComponent>& components() const { return components_; }
    std::uint64_t total_floats() const { return total_; }
    std::uint64_t total_bytes() const { return total_ * 4; }

    std::uint64_t grid_offset(std::uint32_t model, int level) const;
    std::uint64_t weight_offset(std::uint32_t model, int layer) const; // [in][out]
    std::uint64_t bias_offset(std::uint32_t model, int layer) const;

    // Copies one model's parameters (packed: levels, then layers, as in the components)
    // into / out of a buffer laid out with this layout.
    void scatter_model(std::uint32_t model, const std::vector<float>& packed,
                       std::vector<float>& buffer) const;
    std::vector<float> gather_model(std::uint32_t model, const std::vector<float>& buffer) const;

    // A copy of `buffer` in which every layer's weight block [in][out] is stored transposed,
    // [out][in] (biases and grids unchanged): the training backward pass reads it to form
    // d(loss)/d(input) with vector sums over the outputs.
    std::vector<float> transposed_weights(const std::vector<float>& buffer) const;

    // The directory as kernels take it: offset, stride and size (floats) of each component.
    // Throws InvalidArgument past 2^32 floats: callers split larger groups.
    std::vector<std::uint32_t> directory() const;

  private:
    ModelConfig config_;
    std::uint32_t models_ = 0;
    std::vector<CblComponent> components_;
    std::uint64_t total_ = 0;
};

} // namespace noc

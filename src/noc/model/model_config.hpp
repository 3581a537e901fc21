#pragma once
// One configuration object for a NOC model (docs/design.md, "Model"): the multi-resolution grid
// encoding and the ReLU MLP. Kernels are built with it as compile-time defines (to_defines());
// nothing in the kernels hard-codes these numbers.
#include "noc/export/noc_base_export.h"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

// The most parameters (floats) one model may have: 2^26, 256 MiB in fp32. The large model
// (large_model(): 8 levels x 2 features, tables of 2^15) has about 530 thousand, the default 15
// thousand; `noc bake`'s capacity options reach 2^30 (16 levels x 4 features of 2^24 entries),
// and every configuration past this bound is refused by validate(), naming its count. A pack
// declares a model's size by its configuration alone, so this is what bounds it.
constexpr std::uint64_t kMaxModelParams = std::uint64_t{1} << 26;

struct NOC_BASE_EXPORT ModelConfig {
    // Encoding
    int levels = 4;
    int features = 2;             // per level
    int base_resolution = 16;     // cells per side at level 0
    double per_level_scale = 1.5; // 16, 24, 36, 54
    int log2_table_size = 14;     // T = 2^14 entries per level when hashed
    // Network: inputs = levels * features -> hidden x hidden_layers -> 1
    int hidden = 64;
    int hidden_layers = 2;

    int inputs() const { return levels * features; }
    int resolution(int level) const;        // cells per side: floor(base * scale^level)
    bool dense(int level) const;            // (res + 1)^2 vertices fit in the table
    std::uint32_t entries(int level) const; // vertices stored: (res + 1)^2 or T
    std::uint32_t grid_params(int level) const { return entries(level) * features; }
    // Layer l (0-based, hidden_layers + 1 layers): weights in x out, stored [in][out], then
    // out biases.
    int layer_in(int layer) const;
    int layer_out(int layer) const;
    std::uint32_t layer_params(int layer) const;
    int layer_count() const { return hidden_layers + 1; }
    std::uint32_t total_params() const;

    // Throws InvalidArgument when a value is out of what the kernels support, or the model
    // would have more than kMaxModelParams parameters.
    void validate() const;
    std::string to_defines() const; // "-DNOC_LEVELS=4 ..."
    std::string describe() const;   // one line for logs and `noc info`
    bool operator==(const ModelConfig& o) const;
    bool operator!=(const ModelConfig& o) const { return !(*this == o); }
};

} // namespace noc

#pragma once
// N models on the device in the cache buffer layout (docs/design.md, "Cache buffer layout"): each
// group's parameters are uploaded in one transfer with their directory. Groups larger than one
// allocation (or than max_group_bytes) are split into several, transparently: model i lives in
// group group_of(i) at index i - first_model.
#include "noc/export/noc_core_export.h"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/runtime/runtime_cl.hpp"

#include <functional>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT CacheGroup {
    CacheBufferLayout layout;
    std::uint32_t first_model = 0;
    cl::Buffer params;
    cl::Buffer directory;
};

class NOC_CORE_EXPORT CacheBuffer {
  public:
    // model(i) returns the packed parameters of model i (ModelConfig::total_params floats).
    CacheBuffer(Runtime& runtime, const ModelConfig& config, std::uint32_t models,
                const std::function<const std::vector<float>&(std::uint32_t)>& model,
                std::uint64_t max_group_bytes = 0);

    const ModelConfig& config() const { return config_; }
    std::uint32_t models() const { return models_; }
    const std::vector<CacheGroup>& groups() const { return groups_; }
    std::size_t group_of(std::uint32_t model) const;
    std::uint64_t bytes() const;

  private:
    ModelConfig config_;
    std::uint32_t models_;
    std::vector<CacheGroup> groups_;
};

} // namespace noc

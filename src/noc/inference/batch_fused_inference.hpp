#pragma once
// Batch-fused inference (docs/design.md, "Batch-fused inference"): every band texel of every
// model of a cache group inferred by one kernel launch per (group, pool page), the encoding
// and all layers fused, written straight into the texture pool; interior and exterior texels
// are written as exactly 1 and 0 without the network. The serial baseline (one launch per
// model, same kernels and math) is kept for tests and benchmarks. Twin: reference_texture.hpp.
#include "noc/export/noc_core_export.h"
#include "noc/inference/cache_buffer.hpp"
#include "noc/inference/texture_pool.hpp"
#include "noc/runtime/launch.hpp"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT BfiOptions {
    bool stage_local = false; // stage each work-group's MLP in __local
    std::size_t local_size = 16;
    bool infer_all = false; // run the network on every texel (to measure what the mask saves)
};
// From the device's row of runtime/launch_params.hpp.
NOC_CORE_EXPORT BfiOptions default_bfi_options(const DeviceInfo& device);

// The work lists of one inference: built once on the host, uploaded, reused by every run.
struct NOC_CORE_EXPORT BfiPlan {
    int size = 0;
    std::uint32_t models = 0;
    std::uint64_t band_texels = 0;  // texels the network runs on
    std::uint64_t total_texels = 0; // models × size²
    struct Launch {
        std::size_t group = 0;
        std::uint32_t page = 0;
        std::uint32_t first_entry = 0, entries = 0; // work-items of bfi_infer
        std::uint32_t first_masked = 0, masked = 0; // models of bfi_mask_texels
    };
    std::vector<Launch> fused;  // one per (group, page)
    std::vector<Launch> serial; // one per model
    cl::Buffer entries, band, masked_models, masks;
};

struct NOC_CORE_EXPORT BfiStats {
    double seconds = 0;
    std::size_t launches = 0;
};

class NOC_CORE_EXPORT BatchFusedInference {
  public:
    BatchFusedInference(Runtime& runtime, const ModelConfig& config, PoolBackend backend,
                        const BfiOptions& options);

    // masks: models × size² MaskState bytes (model order of `cache`); slots: one per model.
    BfiPlan plan(const CacheBuffer& cache, const std::vector<std::uint8_t>& masks, int size,
                 const std::vector<PoolSlot>& slots) const;
    // Enqueues the launches and waits for them; the time covers launches to completion.
    BfiStats run(const BfiPlan& plan, const CacheBuffer& cache, TexturePool& pool,
                 bool serial = false);

    const BfiOptions& options() const { return options_; }

  private:
    Runtime* runtime_;
    PoolBackend backend_;
    BfiOptions options_;
    std::size_t mask_local_;
    Kernel mask_texels_;
    Kernel infer_;
};

} // namespace noc

#pragma once
// How much memory one glyph's training holds, and the group size a bake streams its glyphs
// through when none is given: the trainer's buffers live for one group, so a bake's peak memory
// follows the group size, not the glyph count (docs/design.md, "Bounded-memory bakes").
#include "noc/export/noc_core_export.h"
#include "noc/model/model_config.hpp"
#include "noc/model/training_settings.hpp"
#include "noc/runtime/device.hpp"

#include <cstdint>

namespace noc {

struct NOC_CORE_EXPORT TrainingMemory {
    std::uint64_t model_bytes = 0;   // one model in the cache buffer layout
    std::uint64_t device_bytes = 0;  // per glyph on the device: state, gradients, samples
    std::uint64_t host_bytes = 0;    // per glyph on the host while its group trains
    std::uint64_t largest_block = 0; // per glyph in the largest single buffer
};

// An upper bound on what Trainer::train allocates per glyph at texture side `size`.
NOC_CORE_EXPORT TrainingMemory training_memory(const ModelConfig& config,
                                               const TrainSettings& settings, int size = 64);

// The memory a group may take: a quarter of the device's global memory (each buffer within its
// largest allocation); on a CPU device, whose memory is the host's and which gains nothing from
// more glyphs in flight than it has cores to fill, at most 256 MiB.
NOC_CORE_EXPORT std::uint64_t group_memory_budget(const DeviceInfo& device);

// Glyphs per group for a bake of `glyphs` glyphs on `device`: as many as the budget holds (at
// least 1, at most `glyphs`).
// Throws InvalidArgument, saying how much is needed and how much there is, when training
// `group` glyphs at once needs more than the device's global memory (on a CPU device, whose
// buffers are host memory, its host copies too), one buffer more than the device's largest
// allocation, or the host copies more than `host_memory` bytes (0: not checked). Before any work.
NOC_CORE_EXPORT void check_group_memory(const DeviceInfo& device, const ModelConfig& config,
                                        const TrainSettings& settings, std::uint32_t group,
                                        std::uint64_t host_memory, int size = 64);

NOC_CORE_EXPORT std::uint32_t auto_group_size(const DeviceInfo& device, const ModelConfig& config,
                                              const TrainSettings& settings, std::uint32_t glyphs,
                                              int size = 64);

} // namespace noc

#include "noc/model/training_memory.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/runtime/kernel_contract.h"

#include <algorithm>

namespace noc {

namespace {
constexpr std::uint64_t kSampleBytes = 4 * sizeof(float); // (x, y, sdf, 0)
constexpr std::uint64_t kCpuGroupBudget = 256ull << 20;
} // namespace

TrainingMemory training_memory(const ModelConfig& config, const TrainSettings& settings, int size) {
    TrainingMemory m;
    m.model_bytes = CacheBufferLayout(config, 1).total_bytes();
    const std::uint64_t texels = std::uint64_t(size) * size;
    const std::uint64_t samples =
        (texels + std::uint64_t(settings.samples.near) + settings.samples.band) * kSampleBytes;
    const ImagePhaseSettings& image = settings.image;
    // Pixels, plus the texel centres near the outline that join them.
    const std::uint64_t pixels =
        image.iterations > 0 ? (std::uint64_t(image.max_pixels) + texels) * kSampleBytes : 0;
    // Parameters, their transposed copy, Adam's two moments; one gradient block per chunk.
    const std::uint64_t gradients = std::uint64_t{NOC_CHUNKS} * m.model_bytes;
    m.largest_block = std::max({gradients, samples, pixels});
    m.device_bytes = 4 * m.model_bytes + gradients + samples + pixels + 64;
    // The exact grid (distances and mask), samples and pixels until they are uploaded, the
    // parameters (initial and read back).
    m.host_bytes = texels * (sizeof(float) + 1) + samples + pixels + 2 * m.model_bytes;
    return m;
}

std::uint64_t group_memory_budget(const DeviceInfo& device) {
    std::uint64_t budget = device.global_mem / 4;
    if (device.is_cpu) budget = std::min(budget, kCpuGroupBudget);
    return budget;
}

std::uint32_t auto_group_size(const DeviceInfo& device, const ModelConfig& config,
                              const TrainSettings& settings, std::uint32_t glyphs, int size) {
    const TrainingMemory m = training_memory(config, settings, size);
    // A CPU device's buffers are host memory: both copies count against one budget.
    const std::uint64_t per = m.device_bytes + (device.is_cpu ? m.host_bytes : 0);
    std::uint64_t g = group_memory_budget(device) / std::max<std::uint64_t>(per, 1);
    if (device.max_alloc > 0) g = std::min(g, device.max_alloc / m.largest_block);
    return static_cast<std::uint32_t>(std::clamp<std::uint64_t>(g, 1, std::max(glyphs, 1u)));
}

} // namespace noc

#include "noc/model/training_memory.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/runtime/kernel_contract.h"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace noc {

namespace {
constexpr std::uint64_t kSampleBytes = 4 * sizeof(float); // (x, y, sdf, 0)
// While the samples are drawn (model/training_samples.cpp), per near or band point: its position
// in doubles, its glyph, and its exact distance and mask byte, beside the samples being built.
constexpr std::uint64_t kDrawnPointBytes = 2 * sizeof(double) + 4 + sizeof(float) + 1;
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
    // The exact grid (distances and mask), samples and pixels until they are uploaded (and the
    // points the samples are drawn from), the parameters (initial and read back). Measured on
    // a CPU device: 4,194,304 near and band samples take about 475 MB a glyph, this 478 MB.
    const std::uint64_t drawn =
        (std::uint64_t(settings.samples.near) + settings.samples.band) * kDrawnPointBytes;
    m.host_bytes = texels * (sizeof(float) + 1) + samples + drawn + pixels + 2 * m.model_bytes;
    return m;
}

std::uint64_t group_memory_budget(const DeviceInfo& device) {
    std::uint64_t budget = device.global_mem / 4;
    if (device.is_cpu) budget = std::min(budget, kCpuGroupBudget);
    return budget;
}

namespace {
std::string bytes_text(std::uint64_t b) {
    char s[64];
    if (b >= (1ull << 30))
        std::snprintf(s, sizeof s, "%.1f GiB", double(b) / double(1ull << 30));
    else
        std::snprintf(s, sizeof s, "%.1f MiB", double(b) / double(1ull << 20));
    return s;
}
} // namespace

void check_group_memory(const DeviceInfo& device, const ModelConfig& config,
                        const TrainSettings& settings, std::uint32_t group,
                        std::uint64_t host_memory, int size) {
    const TrainingMemory m = training_memory(config, settings, size);
    const std::string what = "training " + std::to_string(group) +
                             (group == 1 ? " glyph" : " glyphs at once") + " with " +
                             std::to_string(settings.samples.near) + " near and " +
                             std::to_string(settings.samples.band) + " band samples each";
    const std::string fix = ": train smaller groups or with fewer samples";
    auto refuse = [&](const std::string& need, std::uint64_t bytes, const std::string& have,
                      std::uint64_t limit) {
        throw Error(ErrorKind::InvalidArgument, what + " needs " + bytes_text(bytes) + " of " +
                                                    need + "; " + have + " " + bytes_text(limit) +
                                                    fix);
    };
    const std::uint64_t per_device = m.device_bytes + (device.is_cpu ? m.host_bytes : 0);
    const std::uint64_t on_device = per_device * group, block = m.largest_block * group;
    const std::uint64_t on_host = m.host_bytes * group;
    if (device.global_mem > 0 && on_device > device.global_mem)
        refuse(device.is_cpu ? "memory" : "device memory", on_device,
               "the device " + device.name + " has", device.global_mem);
    if (device.max_alloc > 0 && block > device.max_alloc)
        refuse("memory in one buffer", block, "the device " + device.name + " allocates at most",
               device.max_alloc);
    if (host_memory > 0 && on_host > host_memory)
        refuse("host memory", on_host, "this host has", host_memory);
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

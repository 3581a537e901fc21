// The per-glyph training memory and the group size chosen from a device's memory.
#include "support/test_helpers.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/training_memory.hpp"
#include "noc/model/training_samples.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

using namespace noc;

namespace {

DeviceInfo device(bool gpu, std::uint64_t global, std::uint64_t max_alloc) {
    DeviceInfo d;
    d.is_gpu = gpu;
    d.is_cpu = !gpu;
    d.global_mem = global;
    d.max_alloc = max_alloc;
    return d;
}

} // namespace

TEST_CASE("training memory counts every per-glyph buffer of the trainer", "[model][memory]") {
    const ModelConfig config;
    TrainSettings settings;
    const TrainingMemory m = training_memory(config, settings);
    const std::uint64_t model = CacheBufferLayout(config, 1).total_bytes();
    CHECK(m.model_bytes == model);
    // Parameters, transposed copy, two moments and a gradient block per chunk at least.
    CHECK(m.device_bytes >= (4 + NOC_CHUNKS) * model);
    const std::uint64_t samples = (64 * 64 + 32768 + 16384) * 16ull;
    CHECK(m.device_bytes >= (4 + NOC_CHUNKS) * model + samples);
    CHECK(m.largest_block >= samples);
    CHECK(m.largest_block >= NOC_CHUNKS * model);
    // The image phase adds its pixels.
    settings.image.iterations = 10;
    CHECK(training_memory(config, settings).device_bytes >=
          m.device_bytes + std::uint64_t(settings.image.max_pixels) * 16);

    // The samples a real glyph draws fit the estimate (centres, near and band sections).
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'g'});
    std::vector<const PreparedShape*> shapes = test::shapes_of(glyphs);
    SdfSampler sampler(test::runtime());
    DeviceShapes dev = sampler.upload(shapes);
    std::vector<SdfGrid> grids = sampler.sample_grids(dev, 64, 4.0);
    SampleSettings few;
    few.near = 3000;
    few.band = 2000;
    TrainingSamples s = build_training_samples(sampler, dev, shapes, grids, 4.0, {1}, few);
    TrainSettings small;
    small.samples = few;
    const TrainingMemory sm = training_memory(config, small);
    CHECK(s.samples.size() * sizeof(float) <= sm.largest_block);
    CHECK(s.samples.size() * sizeof(float) + (4 + NOC_CHUNKS) * model <= sm.device_bytes);
}

TEST_CASE("the automatic group size follows the device's memory", "[model][memory]") {
    const ModelConfig config;
    const TrainSettings settings;
    const TrainingMemory m = training_memory(config, settings);
    // A GPU: a quarter of its memory, within its largest allocation.
    const DeviceInfo gpu = device(true, 80ull << 30, 20ull << 30);
    const std::uint32_t g = auto_group_size(gpu, config, settings, 1000000);
    CHECK(g == (20ull << 30) / m.device_bytes);
    CHECK(auto_group_size(gpu, config, settings, 500) == 500); // never more than the glyphs
    const DeviceInfo narrow = device(true, 80ull << 30, 64ull << 20);
    CHECK(auto_group_size(narrow, config, settings, 1000000) == (64ull << 20) / m.largest_block);
    // A CPU: host memory, both copies counted, at most 256 MiB whatever the RAM.
    const DeviceInfo cpu = device(false, 24ull << 30, 6ull << 30);
    const std::uint32_t c = auto_group_size(cpu, config, settings, 1000000);
    CHECK(c == (256ull << 20) / (m.device_bytes + m.host_bytes));
    CHECK(c * (m.device_bytes + m.host_bytes) <= (256ull << 20));
    CHECK(auto_group_size(device(false, 48ull << 30, 12ull << 30), config, settings, 1000000) == c);
    // A bigger model, smaller groups; a tiny device still trains one glyph at a time.
    ModelConfig large = config;
    large.levels = 8;
    large.log2_table_size = 15;
    const TrainingMemory ml = training_memory(large, settings);
    CHECK(ml.device_bytes + ml.host_bytes > 2 * (m.device_bytes + m.host_bytes));
    CHECK(auto_group_size(cpu, large, settings, 1000000) ==
          (256ull << 20) / (ml.device_bytes + ml.host_bytes));
    CHECK(auto_group_size(cpu, large, settings, 1000000) < c / 2);
    CHECK(auto_group_size(device(true, 1 << 20, 1 << 20), config, settings, 100) == 1);
    CHECK(auto_group_size(cpu, config, settings, 0) == 1);
}

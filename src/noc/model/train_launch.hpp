#pragma once
// How one training step is launched (kernels/model/train.cl), for every trainer of NOC models:
// the tile shape (a work-item per (gradient chunk, glyph): CPUs) or the work-group shape (a
// work-group per (chunk, glyph) whose work-items share rounds of samples in __local: GPUs),
// chosen by the per-device launch table; and on a device that cuts long loops short (Mesa's
// llvmpipe, runtime/loop_limit.hpp), one step as several launches over consecutive positions of
// each chunk. Shape, work-group size, round size and split leave the gradients bit-identical.
// Internal: names OpenCL types.
#include "noc/export/noc_core_export.h"
#include "noc/model/model_config.hpp"
#include "noc/model/train_shape.hpp"
#include "noc/runtime/kernel_contract.h"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/runtime_cl.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT TrainLaunchPlan {
    TrainShape shape = TrainShape::Tile;
    std::size_t local = 1;       // work-items per work-group
    std::uint32_t round = 0;     // the work-group shape's samples per round
    std::size_t local_bytes = 0; // the work-group shape's __local scratch
    std::uint32_t positions = 0; // of each chunk per launch (batch / NOC_CHUNKS: one launch)
    std::uint32_t launches = 1;  // per step
};

// The buffers of one step: parameters, their transposed copy and directory, the gradient blocks
// and theirs (model_optimizer.hpp), the sample pool and pixels, each glyph's NocGlyphInfo
// (glyph_step_info) and the per-(glyph, chunk) losses.
struct TrainStepBuffers {
    cl::Buffer params, transposed, directory, gradients, gradient_directory;
    cl::Buffer pool, pixels, glyphs, losses;
};

// Each glyph's NocGlyphInfo from the sample pool's per-glyph sections (4 values each: begin,
// centres, near, band), the image phase's per-glyph pixels (2 each: begin, count; empty for
// none) and the glyphs' 32-bit seeds. Throws InvalidArgument when the counts disagree.
NOC_CORE_EXPORT std::vector<NocGlyphInfo>
glyph_step_info(const std::vector<std::uint32_t>& pool_info,
                const std::vector<std::uint32_t>& pixel_info,
                const std::vector<std::uint32_t>& seeds);

// What a caller may choose instead of the launch table (benches and tests; 0: the table's).
// local and round are capped by what the device has; positions (a multiple of the round or
// tile) splits every step into launches of that many positions of each chunk.
struct TrainLaunchChoice {
    std::optional<TrainShape> shape;
    std::size_t local = 0;
    std::uint32_t round = 0;
    std::uint32_t positions = 0;
};

// What the planner needs of one job's pair of kernels (a training step, the texel feedback's
// backward, a baseline's step): their names, what they train (for errors), the work-group
// shape's __local bytes for a round of samples, and the loop iterations a work-item of either
// shape runs per position (an upper bound, for the split on devices with a loop limit).
struct ChunkJob {
    const char* tile;
    const char* group;
    std::string model;
    std::function<std::size_t(std::uint32_t round)> local_bytes;
    std::function<double(TrainShape shape, std::size_t local, std::uint32_t round)>
        iterations_per_position;
};

// The two kernels of a NOC job (train.cl, texel_feedback.cl) and the loop iterations per position
// its group kernel adds to train.cl's count.
struct ChunkKernels {
    const char* tile;
    const char* group;
    double extra_iterations;
};
NOC_CORE_EXPORT ChunkJob model_chunk_job(const ModelConfig& config, const ChunkKernels& kernels);

// Chooses the shape, work-group size, round and split for `per` positions of each chunk (the
// launch table's choice unless `choice` says otherwise) and returns the chosen kernel. Throws
// NoDevice, before any work, where no launch of a chosen shape fits the device.
NOC_CORE_EXPORT Kernel plan_chunk_launch(Runtime& runtime, const cl::Program& program,
                                         std::uint32_t per, const ChunkJob& job,
                                         const TrainLaunchChoice& choice, TrainLaunchPlan& plan);

// Floats of the work-group shape's __local scratch beside the samples (float4 each) and the
// texel feedback's tile list for a round of `round` samples: what a group kernel's scratch
// argument holds.
NOC_CORE_EXPORT std::size_t group_scratch_floats(const ModelConfig& config, std::uint32_t round);

// The launches of one step under `plan`: `launch` gets st with its round and each launch's
// chunk_begin / chunk_end over `per` positions of each chunk.
NOC_CORE_EXPORT void for_each_launch(const TrainLaunchPlan& plan, std::uint32_t per,
                                     NocTrainStep st,
                                     const std::function<void(const NocTrainStep&)>& launch);

class NOC_CORE_EXPORT TrainStepLauncher {
  public:
    TrainStepLauncher() = default;
    // `program`: a training program of `config` (model_program.hpp). Throws NoDevice, before
    // any work, where no launch of a chosen shape fits the device.
    TrainStepLauncher(Runtime& runtime, const cl::Program& program, const ModelConfig& config,
                      int batch, const TrainLaunchChoice& choice = {});

    const TrainLaunchPlan& plan() const { return plan_; }
    // One training step of G glyphs (every launch of it): st's chunk range and round are set
    // here.
    void run(const TrainStepBuffers& b, std::uint32_t glyphs, NocTrainStep st);

  private:
    ModelConfig config_;
    TrainLaunchPlan plan_;
    std::uint32_t batch_ = 0;
    Kernel kernel_;
};

} // namespace noc

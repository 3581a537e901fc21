#pragma once
// How one NeRF-MLP training step is launched (kernels/baseline/nerf_train.cl): the tile shape or
// the work-group shape, work-group size, round and split chosen as for the NOC's training step
// (model/train_launch.hpp, the per-device launch table), with the baseline's own scratch and
// loop counts. Shape, work-group size, round and split leave the gradients bit-identical.
// Internal: names OpenCL types.
#include "noc/baseline/nerf_config.hpp"
#include "noc/export/noc_core_export.h"
#include "noc/model/train_launch.hpp"

#include <string>
#include <vector>

namespace noc {

// The training program's kernel files, in build order, and the program built with config's
// defines (nerf_train_step, nerf_train_step_group, adam_flat_step).
NOC_CORE_EXPORT std::vector<std::string> nerf_training_sources();
NOC_CORE_EXPORT cl::Program nerf_training_program(Runtime& runtime, const NerfConfig& config);

// Loop iterations a work-item of `shape` runs per batch position (every loop of nerf_train.cl
// and nerf.cl counted as not unrolled, with its trip count plus one): an upper bound, for the
// split on devices with a loop limit.
NOC_CORE_EXPORT double nerf_loop_iterations_per_position(const NerfConfig& config, TrainShape shape,
                                                         std::size_t local, std::uint32_t round);
// Floats of the work-group shape's scratch beside the samples for a round of `round` samples.
NOC_CORE_EXPORT std::size_t nerf_group_scratch_floats(const NerfConfig& config,
                                                      std::uint32_t round);

// The buffers of one step: the G models, their NOC_CHUNKS gradient blocks each, the sample pool,
// each glyph's NocGlyphInfo (model/train_launch.hpp, glyph_step_info) and the per-(glyph, chunk)
// losses.
struct NerfStepBuffers {
    cl::Buffer params, gradients, pool, glyphs, losses;
};

class NOC_CORE_EXPORT NerfStepLauncher {
  public:
    NerfStepLauncher() = default;
    // `program`: nerf_training_program(runtime, config). Throws NoDevice, before any work, where
    // no launch of a chosen shape fits the device.
    NerfStepLauncher(Runtime& runtime, const cl::Program& program, const NerfConfig& config,
                     int batch, const TrainLaunchChoice& choice = {});

    const TrainLaunchPlan& plan() const { return plan_; }
    // One training step of G glyphs (every launch of it): st's batch, chunk range and round are
    // set here.
    void run(const NerfStepBuffers& b, std::uint32_t glyphs, NocTrainStep st);

  private:
    NerfConfig config_;
    TrainLaunchPlan plan_;
    std::uint32_t batch_ = 0;
    Kernel kernel_;
};

} // namespace noc

#pragma once
// The two launch shapes of a training step (kernels/model/train.cl; model/train_launch.hpp runs
// them): the tile shape, a work-item per (gradient chunk, glyph) walking its samples in tiles
// (CPUs); the work-group shape, a work-group per (chunk, glyph) whose work-items share rounds
// of samples in __local (GPUs). Both give bit-identical gradients.
#include "noc/export/noc_core_export.h"
#include "noc/model/model_config.hpp"

#include <cstddef>
#include <cstdint>

namespace noc {

enum class TrainShape { Tile, WorkGroup };
NOC_CORE_EXPORT const char* train_shape_name(TrainShape shape);

// Loop iterations a work-item of `shape` runs per batch position (an upper bound that counts
// every loop of train.cl as not unrolled), for the split on devices with a loop limit. local,
// round: the work-group shape's work-items per work-group and samples per round.
NOC_CORE_EXPORT double train_loop_iterations_per_sample(const ModelConfig& config, TrainShape shape,
                                                        std::size_t local, std::uint32_t round);

} // namespace noc

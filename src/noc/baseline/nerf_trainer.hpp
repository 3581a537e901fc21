#pragma once
// Batched training of one NeRF-MLP baseline per glyph on an OpenCL device, with the NOC
// trainer's samples, batch mix, loss, learning-rate schedule and Adam (TrainSettings; its image
// phase does not apply): one nerf_train_step and one adam_flat_step launch a step for all glyphs.
// Seeded as the NOC is (glyph_seed of the run's seed and the key), and a glyph's model does not
// depend on the glyphs beside it.
#include "noc/baseline/nerf_config.hpp"
#include "noc/export/noc_core_export.h"
#include "noc/geometry/prepared_shape.hpp"
#include "noc/model/train_shape.hpp"
#include "noc/model/trainer.hpp"
#include "noc/model/training_settings.hpp"
#include "noc/runtime/runtime.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace noc {

class NOC_CORE_EXPORT NerfTrainer {
  public:
    // Throws InvalidArgument for a bad configuration or settings, or settings with an image
    // phase (the baseline learns the SDF only).
    NerfTrainer(Runtime& runtime, const NerfConfig& config, const TrainSettings& settings);

    NerfModels train(const std::vector<const PreparedShape*>& shapes,
                     const std::vector<std::uint32_t>& keys, int size = 64,
                     double spread = kDefaultSpread,
                     const std::function<void(const TrainProgress&)>& progress = {});

    // The launch shape of the training steps instead of the launch table's (benches and tests);
    // the result is bit-identical either way.
    void set_shape(TrainShape shape) { shape_ = shape; }
    // The shape the last train() launched its steps in.
    TrainShape last_shape() const { return last_shape_; }

  private:
    Runtime* runtime_;
    NerfConfig config_;
    TrainSettings settings_;
    std::optional<TrainShape> shape_;
    TrainShape last_shape_ = TrainShape::Tile;
};

} // namespace noc

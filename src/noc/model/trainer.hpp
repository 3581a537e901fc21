#pragma once
// Batched training of one NOC per glyph (docs/design.md, "Training") on an OpenCL device: the
// parameters of G glyphs live in one buffer in the cache buffer layout, and each step is one
// train_step and one adam_step launch for all G. Seeded and repeatable on a given device; a
// glyph's model does not depend on the other glyphs of its batch.
#include "noc/export/noc_core_export.h"
#include "noc/geometry/prepared_shape.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/train_shape.hpp"
#include "noc/model/training_settings.hpp"
#include "noc/runtime/runtime.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT TrainProgress {
    int iteration = 0; // steps done
    int iterations = 0;
    double loss = 0; // mean over glyphs of the last step's batch loss
    double elapsed_s = 0;
    double samples_per_s = 0;
    double glyphs_per_s = 0; // glyphs fully trained per second at this pace
    double eta_s = 0;
};

struct NOC_CORE_EXPORT TrainResult {
    CacheBufferLayout layout;            // N = glyphs
    std::vector<float> params;           // in `layout`
    std::vector<SdfGrid> exact;          // exact S×S grids (masks, references)
    std::vector<double> last_loss;       // per glyph, last step
    double seconds = 0;                  // training loop only
    TrainShape shape = TrainShape::Tile; // how the steps were launched
};

class NOC_CORE_EXPORT Trainer {
  public:
    Trainer(Runtime& runtime, const ModelConfig& config, const TrainSettings& settings);

    // keys[g] (the codepoint) seeds glyph g together with settings.seed. settings.iterations SDF
    // steps, then settings.image.iterations steps of the image phase with the same Adam state.
    // `initial` (packed parameters of the G glyphs in their cache buffer layout) starts from a
    // trained model instead of the seeded initialisation: a refine of a baked pack.
    TrainResult train(const std::vector<const PreparedShape*>& shapes,
                      const std::vector<std::uint32_t>& keys, int size = 64,
                      double spread = kDefaultSpread,
                      const std::function<void(const TrainProgress&)>& progress = {},
                      const std::vector<float>* initial = nullptr);

    // The steps of a train(): the SDF phase's and the image phase's.
    int iterations() const { return settings_.iterations + settings_.image.iterations; }

    // Launches the steps in `shape` rather than the per-device launch table's choice (benches
    // and tests compare the two; the parameters are the same either way).
    void set_shape(TrainShape shape) { shape_ = shape; }

  private:
    Runtime* runtime_;
    ModelConfig config_;
    TrainSettings settings_;
    std::optional<TrainShape> shape_;
};

} // namespace noc

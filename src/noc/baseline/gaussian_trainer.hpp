#pragma once
// Batched training of the Gaussian-splatting baseline: every glyph's splats fitted by Adam to
// its exact area coverage at settings.train_size, all glyphs in the same launches (bin,
// forward and loss, backward, Adam, projection per step). Seeded and deterministic: no float
// atomics, every sum in a fixed order, and a glyph's result does not depend on the other
// glyphs of its batch.
#include "noc/baseline/gaussian_config.hpp"
#include "noc/baseline/gaussian_render.hpp"
#include "noc/export/noc_core_export.h"
#include "noc/geometry/prepared_shape.hpp"
#include "noc/runtime/runtime.hpp"

#include <functional>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT GaussianProgress {
    int iteration = 0; // steps done
    int iterations = 0;
    double loss = 0; // mean over glyphs of the last step's loss
    double elapsed_s = 0;
    double eta_s = 0;
};

class NOC_CORE_EXPORT GaussianTrainer {
  public:
    // Validates both (InvalidArgument naming the setting).
    GaussianTrainer(Runtime& runtime, const GaussianConfig& config,
                    const GaussianSettings& settings);

    // keys[g] (the codepoint) seeds glyph g together with settings.seed; `size` is the texel
    // square S the shapes are fitted to (64). Progress is reported every report_every steps.
    GaussianModels train(const std::vector<const PreparedShape*>& shapes,
                         const std::vector<std::uint32_t>& keys, int size = 64,
                         const std::function<void(const GaussianProgress&)>& progress = {});

  private:
    Runtime* runtime_;
    GaussianConfig config_;
    GaussianSettings settings_;
};

} // namespace noc

#pragma once
// The Gaussian-splatting baseline on the device: trained models (what GaussianTrainer makes
// and the evaluation scores) and their rendering, many glyphs per launch.
#include "noc/baseline/gaussian_config.hpp"
#include "noc/export/noc_core_export.h"
#include "noc/runtime/runtime.hpp"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT GaussianModels {
    GaussianConfig config;
    std::uint32_t glyphs = 0;
    int size = 64;                 // the texel square [0, size]² the means live in
    std::vector<float> params;     // [glyph][config.count][kGaussianParams]
    std::vector<double> last_loss; // per glyph: the last training step's loss
    double seconds = 0;            // the training loop only
    // Throws InvalidArgument when the parts do not fit together or a parameter is not finite.
    void validate() const;
};

// Every glyph's opacity image, W×H, top row first, values in [0, 1]: the image of the texel
// square [0, models.size]², pixel centres sampled (twin: ref_gaussian_render). Glyphs render
// in launches of as many as fit a bounded working set.
NOC_CORE_EXPORT std::vector<std::vector<float>>
render_gaussians(Runtime& runtime, const GaussianModels& models, int width, int height);

// One training step's forward and backward on the device, without the update: per glyph the
// mean smooth L1 (beta) of the W×H render against targets[g] (*losses, optional) and its
// gradient in the parameters ([glyph][count][kGaussianParams]). For tests and diagnostics
// (twin: ref_gaussian_loss then ref_gaussian_backward).
NOC_CORE_EXPORT std::vector<float>
gaussian_gradients(Runtime& runtime, const GaussianModels& models,
                   const std::vector<std::vector<float>>& targets, int width, int height,
                   double beta, std::vector<double>* losses = nullptr);

} // namespace noc

#pragma once
// The 2D Gaussian-splatting baseline (the paper's comparison, 3DGS row): per glyph, `count`
// anisotropic 2D Gaussians fitted by Adam to the glyph's exact area coverage and rendered by
// alpha-blended splatting (src/noc/baseline/README.md). This header holds the model's shape
// (GaussianConfig) and the run's settings (GaussianSettings); both are checked by validate()
// because their values come from the command line.
#include "noc/export/noc_base_export.h"
#include "noc/model/training_settings.hpp"

#include <cstdint>
#include <string>

namespace noc {

// One Gaussian's parameters, in this order: mean x, mean y (texel units of the S×S grid, y
// up, like PreparedShape), log scale along its own x and y axes (texels), rotation angle
// (radians, counter-clockwise), opacity logit.
constexpr int kGaussianParams = 6;
// Kernel and twin share these through GaussianConfig::to_defines():
constexpr double kGaussianCutoff = 3.0;     // a splat ends at 3 sigma (Mahalanobis radius)
constexpr double kGaussianAlphaMax = 0.99;  // alpha is clamped below 1 (3DGS)
constexpr int kMaxGaussians = 1 << 16;      // per glyph
constexpr int kMaxGaussianImageSide = 4096; // training and rendering images

struct NOC_BASE_EXPORT GaussianConfig {
    // matching_budget(ModelConfig{}.total_params()): the NOC has 15,417 parameters, 2,569
    // Gaussians have 15,414 (2,570 would have 15,420: the tie goes to the smaller).
    int count = 2569;
    // Scales are kept in [min_scale, max_scale] texels (projected after every step, clamped when
    // rendering): the lower end keeps a splat wider than the training pixels it is fitted at
    // and the upper end bounds the tiles (so the work) a splat touches.
    double min_scale = 0.1;
    double max_scale = 4.0;

    static constexpr int params_per_gaussian = kGaussianParams;
    std::uint32_t total_params() const {
        return static_cast<std::uint32_t>(count) * params_per_gaussian;
    }
    // Throws InvalidArgument naming the setting out of range.
    void validate() const;
    // The kernel's compile-time constants: "-DNOC_GS_PARAMS=6 ...".
    std::string to_defines() const;
    std::string describe() const; // one line for logs
    bool operator==(const GaussianConfig& o) const;
    bool operator!=(const GaussianConfig& o) const { return !(*this == o); }
};

// The configuration whose total_params() is closest to `params` (ties: the smaller count);
// throws InvalidArgument when that count is outside [1, kMaxGaussians].
NOC_BASE_EXPORT GaussianConfig matching_budget(std::uint32_t params);

struct NOC_BASE_EXPORT GaussianSettings {
    int iterations = 1500;
    // Learning rate of every parameter (means in texels, log scales, angles and logits all move
    // by about lr per step under Adam), decayed exponentially to lr * lr_final by the last step.
    double lr = 0.02;
    double lr_final = 0.05;
    AdamSettings adam;
    double huber_beta = 1.0; // smooth L1 on the pixel error (its L2 regime for errors in [0, 1])
    // Side in pixels of the coverage image the Gaussians are fitted to: the evaluation's 512, as
    // splats fitted at a coarser grid blur their edges at 512 (README.md: 33.8 dB at 256 vs
    // 40.4 dB at 512 on Arimo 'A', 500 steps).
    int train_size = 512;
    int subrows = 64;       // the training coverage's sub-scanlines per pixel
    std::uint64_t seed = 1; // with the glyph's key (codepoint): glyph_seed()
    // Initialisation: means drawn where the coverage is (by coverage), isotropic scales of
    // init_scale * sqrt(covered area / count) texels, opacity init_opacity.
    double init_scale = 1.0;
    double init_opacity = 0.5;
    int report_every = 100; // steps between progress reports (each one syncs)
    // Throws InvalidArgument naming the first setting out of range.
    void validate() const;
};

// The learning rate of step t (0-based): lr * lr_final^(t / (iterations - 1)).
NOC_BASE_EXPORT double gaussian_learning_rate(const GaussianSettings& settings, int step);

} // namespace noc

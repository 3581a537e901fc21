#pragma once
// The C++ twin of the Gaussian-splatting baseline (kernels/baseline/gaussian_splat.cl), in
// double precision: one glyph's forward render, the image loss, the backward pass, the
// projection after each Adam step and the seeded initialisation.
//
// Splat i at pixel centre p (texel units, y up): d = p - mean_i, rotated into the splat's axes
// (u, v); q = u²/sx² + v²/sy²; alpha_i = min(alpha_max, sigmoid(logit_i) * g(q)) with
// g(q) = (exp(-q/2) - exp(-c²/2)) / (1 - exp(-c²/2)) for q < c² (c = kGaussianCutoff) and 0
// beyond: the Gaussian lowered to reach 0 at its cut-off, so a splat has no edge (the render
// is continuous in the parameters, and kernel and twin agree where a pixel sits on the cut).
// Pixel opacity O = 1 - prod_i (1 - alpha_i): order-independent for one channel, and
// dO/dalpha_i = prod_{j != i} (1 - alpha_j). Scales are exp of the log scales clamped to
// [log_min, log_max] (GaussianConfig; the derivative is 1 on the closed interval).
#include "noc/baseline/gaussian_config.hpp"
#include "noc/export/noc_base_export.h"

#include <cstdint>
#include <vector>

namespace noc {

// The log-scale bounds as the kernel sees them (floats, so that twin and kernel agree on
// which side of a bound a projected scale lies).
NOC_BASE_EXPORT float gaussian_log_min_scale(const GaussianConfig& config);
NOC_BASE_EXPORT float gaussian_log_max_scale(const GaussianConfig& config);

// The W×H opacity image (top row first) of one glyph's config.count Gaussians
// (params: [count][kGaussianParams]) over the texel square [0, size]²; pixel (x, y) is the
// point ((x + ½) size / W, size - (y + ½) size / H).
NOC_BASE_EXPORT std::vector<double> ref_gaussian_render(const GaussianConfig& config,
                                                        const std::vector<double>& params, int size,
                                                        int width, int height);

// The mean over pixels of smooth L1 (beta) of image - target; *dpixel (optional) receives
// d loss / d image.
NOC_BASE_EXPORT double ref_gaussian_loss(const std::vector<double>& image,
                                         const std::vector<float>& target, double beta,
                                         std::vector<double>* dpixel);

// d/dparams of sum_p dpixel[p] * O_p (the chain rule's last step: dpixel = d loss / d O).
NOC_BASE_EXPORT std::vector<double> ref_gaussian_backward(const GaussianConfig& config,
                                                          const std::vector<double>& params,
                                                          int size, int width, int height,
                                                          const std::vector<double>& dpixel);

// One glyph's opacity 1 - prod_i (1 - alpha_i) at the point (x, y) (texel units of the square
// [0, size]², y up), as ref_gaussian_render gives it at a pixel centre: the real-time scene's
// twin (GaussianSceneRenderer) samples a glyph at arbitrary points.
NOC_BASE_EXPORT double ref_gaussian_opacity_at(const GaussianConfig& config,
                                               const std::vector<double>& glyph_params, int size,
                                               double x, double y);

// After each Adam step: log scales into [log_min, log_max], means into [-size, 2 size] (a
// splat that far off the square can only be lost; this keeps the numbers sane).
NOC_BASE_EXPORT void ref_gaussian_project(const GaussianConfig& config, std::vector<float>& params,
                                          int size);

// One glyph's initial parameters from its training coverage (train_size², top row first, of
// the texel square [0, size]²), seeded (splitmix64, the same on every platform): means at
// points drawn by coverage, isotropic scales of settings.init_scale * sqrt(covered area /
// count) texels within the config's bounds, angles uniform, opacity settings.init_opacity. An
// empty glyph gets means uniform over the square and opacity 1e-4.
NOC_BASE_EXPORT std::vector<float> init_gaussians(const GaussianConfig& config,
                                                  const GaussianSettings& settings,
                                                  const std::vector<float>& coverage,
                                                  int train_size, int size, std::uint64_t seed);

} // namespace noc

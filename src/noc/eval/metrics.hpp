#pragma once
// Image quality metrics (docs/design.md, "Evaluation") on single-channel float images in [0, 1]:
// PSNR (peak 1, identical images count as 100 dB), SSIM (Wang et al. 2004: Gaussian window
// sigma 1.5, 11×11, K1 = 0.01, K2 = 0.03, data range 1, averaged over the windows that fit inside
// the image, as Wang's reference code does) and pixel RMSE.
#include "noc/export/noc_base_export.h"

#include <vector>

namespace noc {

NOC_BASE_EXPORT double rmse(const std::vector<float>& a, const std::vector<float>& b);
NOC_BASE_EXPORT double psnr(const std::vector<float>& a, const std::vector<float>& b);
NOC_BASE_EXPORT double ssim(const std::vector<float>& a, const std::vector<float>& b, int width,
                            int height);

struct NOC_BASE_EXPORT QualityScores {
    double psnr = 0, ssim = 0, rmse = 0;
};
NOC_BASE_EXPORT QualityScores score_images(const std::vector<float>& candidate,
                                           const std::vector<float>& reference, int width,
                                           int height);

} // namespace noc

#pragma once
// The alpha test and blend every renderer uses (docs/design.md, "Rendering"): bilinear sample
// at the pixel's point with the texel-centre convention and clamp to edge, opacity
// o = clamp((sdf - t_o) 2 r k + 0.5, 0, 1) with k output pixels per texel, then
// blend(fore, back, o). The settings, and the plain C++ twin of kernels/render/render_path.cl.
#include "noc/export/noc_base_export.h"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>
#include <vector>

namespace noc {

struct NOC_BASE_EXPORT RenderSettings {
    float threshold = 0.5f;                            // t_o
    float spread = static_cast<float>(kDefaultSpread); // r, texels
    // Output pixels per texel; 0 derives it from the sizes (out_w / tex_size, e.g. 8 for 512/64).
    float pixels_per_texel = 0.0f;
    float foreground = 1.0f; // white on black, as the evaluation renders
    float background = 0.0f;
};

// The fill's pixels per texel for a render at k: k, but never below 1 / (2 r), where a saturated
// exterior texel (r texels or more outside) would still draw (0.5 − r k > 0); the twin of
// noc_fill_k in kernels/render/render_path.cl.
inline double fill_pixels_per_texel(double k, double spread) {
    return std::max(k, 0.5 / spread);
}

// k used for a render of a tex_size texture into out_w × out_h pixels.
NOC_BASE_EXPORT float render_pixels_per_texel(const RenderSettings& s, int tex_size, int out_w,
                                              int out_h);

// Throws InvalidArgument unless the texture holds tex_size² texels and the sizes are sane.
NOC_BASE_EXPORT void check_render_sizes(std::size_t texels, int tex_size, int out_w, int out_h);

// The twin (double-precision bilinear): out_w×out_h floats, top row first.
NOC_BASE_EXPORT std::vector<float> render_alpha_reference(const std::vector<float>& texture,
                                                          int tex_size, int out_w, int out_h,
                                                          const RenderSettings& settings = {});

// The twin of kernels/render/render_backward.cl: d(loss)/d(texel) (tex_size² values, top row
// first) for d(loss)/d(pixel) = dout (out_w × out_h) of render_alpha_reference, in double
// precision, scattered from each pixel to the texels it samples. The opacity clamp passes no
// gradient where it saturates (and at its ends).
NOC_BASE_EXPORT std::vector<double>
render_alpha_backward_reference(const std::vector<float>& texture, int tex_size, int out_w,
                                int out_h, const RenderSettings& settings,
                                const std::vector<float>& dout);

} // namespace noc

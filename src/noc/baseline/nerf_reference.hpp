#pragma once
// The plain C++ twin of the NeRF-MLP baseline's kernels (kernels/baseline/nerf*.cl) in double
// precision: the frequency encoding, the MLP forward and backward for one sample, one training
// step of one glyph (the NOC's samples and batch choice, train_sample_index), the seeded
// initialisation, and a render (the network at every pixel centre, alpha-tested as the render
// path does). One model's parameters: layer by layer, weights [in][out] then biases.
#include "noc/baseline/nerf_config.hpp"
#include "noc/export/noc_base_export.h"
#include "noc/model/train_reference.hpp"
#include "noc/render/render_reference.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// gamma(u, v) for a point of the unit square: inputs() values.
NOC_BASE_EXPORT std::vector<double> nerf_encode_reference(const NerfConfig& config, double u,
                                                          double v);

// One sample's forward pass, kept for the backward pass.
struct NOC_BASE_EXPORT NerfTrace {
    std::vector<double> encoding;
    std::vector<std::vector<double>> hidden; // post-ReLU, per hidden layer
    double out = 0;
};

NOC_BASE_EXPORT NerfTrace nerf_forward_reference(const NerfConfig& config,
                                                 const std::vector<float>& model, double u,
                                                 double v);
// Adds dout * d(out)/d(params) into grad (total_params() values).
NOC_BASE_EXPORT void nerf_backward_reference(const NerfConfig& config,
                                             const std::vector<float>& model,
                                             const NerfTrace& trace, double dout,
                                             std::vector<double>& grad);

// He-uniform weights (±sqrt(6 / fan_in)) for the ReLU layers, ±sqrt(3 / fan_in) for the linear
// output, hidden biases 0 and the output bias 0.5 (the outline): the NOC's initialisation.
NOC_BASE_EXPORT std::vector<float> nerf_init(const NerfConfig& config, std::uint64_t seed);

// One step of nerf_train_step for one glyph: samples as reference_train_step takes them.
NOC_BASE_EXPORT TrainStepReference nerf_train_step_reference(
    const NerfConfig& config, const std::vector<float>& model, const std::vector<float>& samples,
    std::uint32_t n_centres, std::uint32_t n_near, std::uint32_t n_band, std::uint32_t seed32,
    std::uint32_t step, std::uint32_t batch, double huber_beta, std::uint32_t take_centres,
    std::uint32_t take_near);

// An out_w × out_h image of the unit square (top row first): at a pixel whose texel of the
// tex_size² mask is band, the network at the pixel's centre; elsewhere 1 (interior) or 0; then
// alpha-tested and blended with `settings` at the pixels per texel of a tex_size texture.
NOC_BASE_EXPORT std::vector<float> nerf_render_reference(const NerfConfig& config,
                                                         const std::vector<float>& model,
                                                         const std::vector<std::uint8_t>& mask,
                                                         int tex_size, int out_w, int out_h,
                                                         const RenderSettings& settings = {});

// Scene texture `texture` (model and mask of `models`) at (u, v) of its square (u right, v down,
// in [0, 1)) drawn at kpx on-screen pixels per texel: the opacity nerf_scene_shade composites
// (the InstanceOpacity of render_scene_opacity_reference).
NOC_BASE_EXPORT double
nerf_scene_opacity_reference(const NerfModels& models, std::uint32_t texture, double u, double v,
                             double kpx, float threshold = 0.5f,
                             float spread = static_cast<float>(kDefaultSpread));

} // namespace noc

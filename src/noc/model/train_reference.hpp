#pragma once
// The plain C++ twin of one train_step launch for one glyph (kernels/model/train.cl): which
// samples of the glyph's sections each batch position takes, and the loss and the gradient of
// the whole batch, in double precision, summed over what the kernel splits into NOC_CHUNKS
// gradient blocks.
#include "noc/export/noc_base_export.h"
#include "noc/model/model_config.hpp"

#include <cstdint>
#include <vector>

namespace noc {

NOC_BASE_EXPORT std::uint32_t train_hash(std::uint32_t x);

// The sample that batch position s of step `step` takes: an index into the glyph's sections
// (centres, then near, then band, then the image phase's pixels). seed32: the high 32 bits of
// the glyph's seed.
NOC_BASE_EXPORT std::uint32_t train_sample_index(std::uint32_t seed32, std::uint32_t step,
                                                 std::uint32_t s, std::uint32_t take_centres,
                                                 std::uint32_t take_near, std::uint32_t n_centres,
                                                 std::uint32_t n_near, std::uint32_t n_band,
                                                 std::uint32_t take_pixels = 0,
                                                 std::uint32_t n_pixels = 0);

struct NOC_BASE_EXPORT TrainStepReference {
    double loss = 0;          // mean smooth L1 over the batch
    std::vector<double> grad; // d(loss)/d(params), packed order
};

// The image phase's part of a step: the glyph's pixels ((x, y, coverage, slope) each, or
// (x, y, sdf, -weight) for a weighted texel centre), how many batch positions take them, and the
// image loss's weight.
struct NOC_BASE_EXPORT PixelBatch {
    std::vector<float> pixels;
    std::uint32_t take = 0;
    double weight = 1.0;
};

// samples: (x, y, sdf, unused) per sample of this glyph, its three sections back to back.
NOC_BASE_EXPORT TrainStepReference reference_train_step(
    const ModelConfig& config, const std::vector<float>& model, const std::vector<float>& samples,
    std::uint32_t n_centres, std::uint32_t n_near, std::uint32_t n_band, std::uint32_t seed32,
    std::uint32_t step, std::uint32_t batch, double huber_beta, std::uint32_t take_centres,
    std::uint32_t take_near, const PixelBatch& pixels = {});

// The twins of kernels/model/texel_feedback.cl for one model: the clamped network output at the
// texel centres of a size×size grid (top row first), and d(loss)/d(params) for d(loss)/d(texel)
// = dtex, through the clamp as texel_backward passes it (zero where saturated and pushed further
// out).
NOC_BASE_EXPORT std::vector<double>
reference_texel_forward(const ModelConfig& config, const std::vector<float>& model, int size);
NOC_BASE_EXPORT std::vector<double> reference_texel_backward(const ModelConfig& config,
                                                             const std::vector<float>& model,
                                                             int size,
                                                             const std::vector<float>& dtex);

} // namespace noc

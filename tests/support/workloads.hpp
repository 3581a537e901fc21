#pragma once
// One description per kernel workload, shared by its test and its benchmark (as CLBlast's
// test/routines do): how the inputs are made, and the FLOP and byte counts a benchmark sets
// against the device's measured limits.
#include "noc/geometry/shape.hpp"
#include "noc/model/model_config.hpp"
#include "noc/render/scene.hpp"
#include "noc/runtime/runtime.hpp"

#include <cstdint>
#include <vector>

namespace noc::workload {

// --- Training (kernels/model/train.cl: train_step + adam_step) -------------------------------
// FLOP per training sample: forward 2*in*out per layer, backward 2*in*out for the weight
// gradient and 2*in*out for the input gradient, plus the encoding's bilinear gather and scatter.
double train_flop_per_sample(const ModelConfig& config);

// --- Batch-fused inference (kernels/inference/batch_fused_inference.cl) ----------------------
// FLOP per band texel: the MLP's multiply-adds and the encoding's bilinear gather.
double bfi_flop_per_band_texel(const ModelConfig& config);

// `models` models of the default configuration over the masks of real glyphs (62 Arimo glyphs
// repeated), each with one of `distinct` random parameter sets.
struct BfiModels {
    ModelConfig config;
    int size = 64;
    std::uint32_t models = 0;
    std::vector<std::uint8_t> masks;        // models × size², MaskState bytes
    std::vector<std::vector<float>> params; // model i uses params[i % params.size()]
    const std::vector<float>& model(std::uint32_t i) const { return params[i % params.size()]; }
};
BfiModels bfi_models(Runtime& runtime, std::uint32_t models, std::uint32_t distinct = 62);

// --- Shape preprocessing (geometry/shape_preprocess.hpp) ---------------------------------------
// A polygon of `points` seeded random points on a ring (radius 20-28 texels about (32, 32)) in
// random order: it crosses itself about points^2 / 6 times, the hostile case.
Shape crossing_polygon(int points, std::uint64_t seed);

// --- Real-time rasterizer (kernels/render/rasterizer.cl) -------------------------------------
// Arithmetic per pixel an instance covers in shade_span: transform to texture space 8,
// bilinear 13, opacity 5, premultiplied "over" 12 (the inside test and the gathers not counted).
constexpr double kRasterFlopPerCoveredPixel = 38;
// Pixels inside the instances' squares (unclipped).
double raster_covered_pixels(const Scene& scene);
// Bytes a frame moves: frame writes, per-pixel tile-list reads, 4 texel reads per covered pixel
// and the instance data.
double raster_bytes_per_frame(const Scene& scene, std::uint64_t binned_pairs);

} // namespace noc::workload

#pragma once
// The plain C++ (double precision) twin of kernels/model/model.cl and the Adam step of
// kernels/model/train.cl. One model's parameters are "packed": grid levels in order, then each
// layer's weights [in][out] followed by its biases — the order of the CBL components.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/shape.hpp"
#include "noc/model/model_config.hpp"
#include "noc/model/training_settings.hpp"

#include <cstdint>
#include <vector>

namespace noc {

NOC_BASE_EXPORT std::size_t packed_grid_offset(const ModelConfig& c, int level);
NOC_BASE_EXPORT std::size_t packed_layer_offset(const ModelConfig& c,
                                                int layer); // weights; biases follow

// Vertex index of (x, y) at a level: dense row-major, or instant-ngp's spatial hash.
NOC_BASE_EXPORT std::uint32_t grid_vertex_index(const ModelConfig& c, int level, std::uint32_t x,
                                                std::uint32_t y);

NOC_BASE_EXPORT std::vector<double> ref_encode(const ModelConfig& c,
                                               const std::vector<float>& params, Vec2 pos);
// Adds d(loss)/d(grid) for upstream gradient denc into grad (total_params entries).
NOC_BASE_EXPORT void ref_encode_backward(const ModelConfig& c, Vec2 pos,
                                         const std::vector<double>& denc,
                                         std::vector<double>& grad);

struct NOC_BASE_EXPORT MlpTrace {
    std::vector<std::vector<double>> act; // post-ReLU activations of each hidden layer
    double out = 0;
};
NOC_BASE_EXPORT double ref_mlp_forward(const ModelConfig& c, const std::vector<float>& params,
                                       const std::vector<double>& x, MlpTrace* trace = nullptr);
// Adds weight/bias gradients into grad and returns d(loss)/d(x), for d(loss)/d(out) = dout.
NOC_BASE_EXPORT std::vector<double> ref_mlp_backward(const ModelConfig& c,
                                                     const std::vector<float>& params,
                                                     const std::vector<double>& x,
                                                     const MlpTrace& trace, double dout,
                                                     std::vector<double>& grad);

NOC_BASE_EXPORT double ref_predict(const ModelConfig& c, const std::vector<float>& params,
                                   Vec2 pos);

// Smooth L1 with PyTorch's beta convention; returns the loss, writes d(loss)/d(e).
NOC_BASE_EXPORT double ref_smooth_l1(double e, double beta, double* grad);

// One Adam step at step number t (1-based) with learning rate lr.
NOC_BASE_EXPORT void ref_adam_step(std::vector<float>& params, std::vector<float>& m,
                                   std::vector<float>& v, const std::vector<double>& grad,
                                   double lr, int t, const AdamSettings& s);

} // namespace noc

#pragma once
// The NeRF-MLP baseline's model (Mildenhall et al. 2021, adapted to a glyph's 2D signed
// distance): the frequency (positional) encoding of (u, v) and a deeper ReLU MLP whose skip layer
// takes the encoding again, trained per glyph on the same samples, loss and optimiser as a NOC.
// It has no grid to bake into a texture cheaply, so it is inferred at every pixel it draws.
// Kernels are built with to_defines(); nothing in them hard-codes these numbers.
#include "noc/export/noc_base_export.h"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

struct NOC_BASE_EXPORT NerfConfig {
    // gamma(p) = (p, sin(2^k pi p), cos(2^k pi p) for k < frequencies) per coordinate, with p
    // mapped to [-1, 1].
    int frequencies = 4;
    int hidden = 64;
    int hidden_layers = 4;
    // The hidden layer (1..hidden_layers - 1) whose input is its predecessor's output and the
    // encoding concatenated; 0: none.
    int skip = 2;

    int inputs() const { return 2 + 4 * frequencies; }
    int layer_count() const { return hidden_layers + 1; }
    int layer_in(int layer) const;
    int layer_out(int layer) const;
    std::uint32_t layer_params(int layer) const; // weights [in][out], then out biases
    std::uint32_t layer_offset(int layer) const; // within one model's parameters
    std::uint32_t total_params() const;

    // Throws InvalidArgument when a value is out of what the kernels support.
    void validate() const;
    std::string to_defines() const; // "-DNERF_FREQUENCIES=8 ..."
    std::string describe() const;
    bool operator==(const NerfConfig& o) const;
    bool operator!=(const NerfConfig& o) const { return !(*this == o); }
};

// Trained models of `glyphs` glyphs, fitted to size×size textures (their outlines in its texel
// units), total_params() floats each, back to back, with each glyph's valid-region mask at that
// size: the network is trained on the band (the NOC's samples) and drawn there, and interior and
// exterior come from the mask, as a NOC's texture does.
struct NOC_BASE_EXPORT NerfModels {
    NerfConfig config;
    std::uint32_t glyphs = 0;
    int size = 64;
    std::vector<float> params;
    std::vector<std::uint8_t> masks; // size×size MaskState values per glyph, top row first
    std::vector<double> last_loss;   // per glyph, the last step's
    double seconds = 0;              // the training loop
};

} // namespace noc

#pragma once
// Every setting of a training run in one place (defaults = the paper's offline settings,
// docs/design.md "Training"), stored in packs as numbers so a pack records how to re-bake it.
#include "noc/runtime/kernel_contract.h"

#include <cstdint>

namespace noc {

struct AdamSettings {
    double beta1 = 0.9, beta2 = 0.99, eps = 1e-15;
};

// The per-glyph sample sections drawn once before training (training_samples.hpp).
struct SampleSettings {
    int near = 32768;         // points near the visible curves
    int band = 16384;         // uniform points in the band texels
    double near_offset = 0.1; // texels: half of the near points lie this close to the outline
};

// A batch is split into NOC_CHUNKS gradient blocks of NOC_TILE-sample steps.
constexpr int kBatchQuantum = NOC_CHUNKS * NOC_TILE;

struct TrainSettings {
    int iterations = 3000;
    int batch = 16384; // samples per glyph per step; a multiple of kBatchQuantum
    double lr = 1e-2;
    double lr_decay = 0.1; // multiplied in every decay_every steps
    int decay_every = 1000;
    AdamSettings adam;
    double huber_beta = 1.0; // smooth L1 beta (PyTorch's default)
    std::uint64_t seed = 1;
    double frac_centres = 0.85; // of each batch, from the band texel centres
    double frac_near = 0.10;    // from the near-outline section; the rest from the band
    SampleSettings samples;
    int report_every = 100; // steps between progress reports (each one syncs)
    // Throws InvalidArgument naming the first setting out of range.
    void validate() const;
};

// The learning rate of step t (0-based): lr * lr_decay^floor(t / decay_every).
double learning_rate(const TrainSettings& settings, int step);

} // namespace noc

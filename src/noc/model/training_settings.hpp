#pragma once
// Every setting of a training run in one place (defaults = the paper's offline settings,
// docs/design.md "Training"), stored in packs as numbers so a pack records how to re-bake it.
#include "noc/export/noc_base_export.h"
#include "noc/runtime/kernel_contract.h"

#include <cstdint>

namespace noc {

struct NOC_BASE_EXPORT AdamSettings {
    double beta1 = 0.9, beta2 = 0.99, eps = 1e-15;
};

// The per-glyph sample sections drawn once before training (training_samples.hpp).
struct NOC_BASE_EXPORT SampleSettings {
    int near = 32768;         // points near the visible curves
    int band = 16384;         // uniform points in the band texels
    double near_offset = 0.1; // texels: half of the near points lie this close to the outline
};

// The image phase (docs/design.md, "Image-space training"): after the SDF steps, more steps in
// which part of each batch is pixel centres of the glyph rendered at display sizes, with the
// image loss between their opacity and the outline's exact area coverage — what a reader sees at
// that magnification — beside the SDF samples (L_rec). Adam's state carries over.
enum class ImageTarget {
    Coverage, // the pixel's exact area coverage (the vector reference)
    ExactSdf  // the exact signed distance alpha-tested at the pixel's centre
};

struct NOC_BASE_EXPORT ImagePhaseSettings {
    int iterations = 0; // 0: no image phase
    ImageTarget target = ImageTarget::Coverage;
    // w_image; the SDF samples keep weight 1. A pixel's error is 2rk (64 at 512) times the
    // field's, so a small weight balances them (docs/measurements.md, "Image-space training").
    double weight = 0.005;
    double lr = 3e-3; // decayed exponentially to lr * lr_final over the phase
    double lr_final = 0.1;
    double frac_pixels = 0.5; // of each batch; the SDF sections share the rest in their ratios
    int display_size = 512;   // the frame's side in pixels (noc eval's), always one of the sizes
    int random_sizes = 2;     // more frames per glyph at sizes drawn from [display/2, 2 display]
    int subrows = 64;         // the coverage's sub-scanlines per pixel
    int max_pixels = 1 << 17; // per glyph (a deterministic subset beyond it)
    // The texture's own texel centres within edge_texels of the outline join the pixels as SDF
    // samples weighted edge_weight * weight * (2 r k)^2 at the display size's k: what a unit
    // error costs a display pixel, so the texture at its own size (magnified, as Table 1
    // renders it) keeps its accuracy while the phase sharpens the field between its texels.
    double edge_texels = 1.5;
    double edge_weight = 10.0;
};

// A batch is split into NOC_CHUNKS gradient blocks of NOC_TILE-sample steps.
constexpr int kBatchQuantum = NOC_CHUNKS * NOC_TILE;

struct NOC_BASE_EXPORT TrainSettings {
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
    ImagePhaseSettings image;
    int report_every = 100; // steps between progress reports (each one syncs)
    // The NOC trainer's reports come also sooner, about this many seconds apart at the measured
    // pace, the first after the first step (model/training_loop.hpp, ReportSchedule); 0: only
    // every report_every steps. Changes no result.
    double report_seconds = 5.0;
    // Throws InvalidArgument naming the first setting out of range.
    void validate() const;
};

// Every setting equal (report_every and report_seconds aside: they change no result).
NOC_BASE_EXPORT bool same_training(const TrainSettings& a, const TrainSettings& b);

// The learning rate of step t (0-based): lr * lr_decay^floor(t / decay_every).
NOC_BASE_EXPORT double learning_rate(const TrainSettings& settings, int step);
// The learning rate of the image phase's step t (0-based).
NOC_BASE_EXPORT double image_learning_rate(const ImagePhaseSettings& settings, int step);

} // namespace noc

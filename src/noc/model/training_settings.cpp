#include "noc/model/training_settings.hpp"

#include "noc/model/lr_schedule.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace noc {

void TrainSettings::validate() const {
    auto bad = [](const std::string& w) {
        throw Error(ErrorKind::InvalidArgument, "training: " + w);
    };
    if (iterations < 0 || iterations > 10000000) bad("iterations out of range");
    if (batch < kBatchQuantum || batch > (1 << 24) || batch % kBatchQuantum != 0)
        bad("batch must be a positive multiple of " + std::to_string(kBatchQuantum) +
            " up to 2^24");
    if (!(lr > 0) || !(lr_decay > 0) || decay_every < 1 || !std::isfinite(lr) ||
        !std::isfinite(lr_decay))
        bad("learning-rate schedule invalid");
    if (!(adam.beta1 >= 0 && adam.beta1 < 1) || !(adam.beta2 >= 0 && adam.beta2 < 1) ||
        !(adam.eps > 0))
        bad("Adam settings invalid");
    if (!(huber_beta > 0)) bad("smooth L1 beta must be positive");
    if (!(frac_centres >= 0) || !(frac_near >= 0) || frac_centres + frac_near > 1)
        bad("batch fractions must be non-negative and sum to at most 1");
    if (samples.near < 0 || samples.band < 0 || samples.near > (1 << 22) ||
        samples.band > (1 << 22))
        bad("sample counts out of range");
    if (!(samples.near_offset > 0 && samples.near_offset <= 64))
        bad("near offset must be in (0, 64] texels");
    if (report_every < 1) bad("report interval must be positive");
    if (!(report_seconds >= 0 && report_seconds <= 86400))
        bad("report seconds must be in [0, 86400]");
    const ImagePhaseSettings& im = image;
    if (im.iterations < 0 || im.iterations > 10000000) bad("image iterations out of range");
    if (!(im.weight >= 0 && im.weight <= 1e6)) bad("image weight must be in [0, 1e6]");
    if (!(im.lr > 0 && im.lr <= 1) || !(im.lr_final > 0 && im.lr_final <= 1))
        bad("image-phase learning rate invalid");
    if (!(im.frac_pixels > 0 && im.frac_pixels < 1))
        bad("image-phase pixel fraction must be in (0, 1)");
    if (im.display_size < 16 || im.display_size > 4096)
        bad("image-phase display size must be 16 to 4096 pixels");
    if (im.random_sizes < 0 || im.random_sizes > 16) bad("image-phase random sizes: 0 to 16");
    if (im.subrows < 1 || im.subrows > 256) bad("image-phase sub-scanlines: 1 to 256");
    if (im.max_pixels < 1 || im.max_pixels > (1 << 22)) bad("image-phase pixels out of range");
    if (!(im.edge_texels >= 0 && im.edge_texels <= 64)) bad("image-phase edge texels: 0 to 64");
    if (!(im.edge_weight >= 0 && im.edge_weight <= 1e6)) bad("image-phase edge weight: 0 to 1e6");
}

double learning_rate(const TrainSettings& s, int step) {
    return LrSchedule::stepped(s.lr, s.lr_decay, s.decay_every).at(step);
}

double image_learning_rate(const ImagePhaseSettings& s, int step) {
    return LrSchedule::smooth(s.lr, s.lr_final, s.iterations).at(step);
}

bool same_training(const TrainSettings& a, const TrainSettings& b) {
    const ImagePhaseSettings &ia = a.image, &ib = b.image;
    const bool image = ia.iterations == ib.iterations && ia.target == ib.target &&
                       ia.weight == ib.weight && ia.lr == ib.lr && ia.lr_final == ib.lr_final &&
                       ia.frac_pixels == ib.frac_pixels && ia.display_size == ib.display_size &&
                       ia.random_sizes == ib.random_sizes && ia.subrows == ib.subrows &&
                       ia.max_pixels == ib.max_pixels && ia.edge_texels == ib.edge_texels &&
                       ia.edge_weight == ib.edge_weight;
    return image && a.iterations == b.iterations && a.batch == b.batch && a.lr == b.lr &&
           a.lr_decay == b.lr_decay && a.decay_every == b.decay_every &&
           a.adam.beta1 == b.adam.beta1 && a.adam.beta2 == b.adam.beta2 &&
           a.adam.eps == b.adam.eps && a.huber_beta == b.huber_beta && a.seed == b.seed &&
           a.frac_centres == b.frac_centres && a.frac_near == b.frac_near &&
           a.samples.near == b.samples.near && a.samples.band == b.samples.band &&
           a.samples.near_offset == b.samples.near_offset;
}

} // namespace noc

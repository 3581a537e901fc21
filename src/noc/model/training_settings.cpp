#include "noc/model/training_settings.hpp"

#include "noc/runtime/errors.hpp"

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
}

double learning_rate(const TrainSettings& s, int step) {
    return s.lr * std::pow(s.lr_decay, step / s.decay_every);
}

} // namespace noc

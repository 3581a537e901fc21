#pragma once
// The learning-rate schedule of every optimiser of noc, written once: an exponential decay. At
// step t (0-based) the rate is lr * factor^e(t), with e(t) = floor(t / every) for a stepped decay
// (the bake's SDF steps: lr_decay every decay_every steps) or e(t) = t / max(1, steps - 1) for a
// smooth decay that reaches lr * factor at the last of `steps` steps (the image phase, the
// Gaussian baseline, the edits).
#include "noc/export/noc_base_export.h"

namespace noc {

class NOC_BASE_EXPORT LrSchedule {
  public:
    static LrSchedule stepped(double lr, double factor, int every);
    static LrSchedule smooth(double lr, double final_factor, int steps);
    double at(int step) const;

  private:
    LrSchedule(double lr, double factor, int every, int steps)
        : lr_(lr), factor_(factor), every_(every), steps_(steps) {}
    double lr_, factor_;
    int every_, steps_; // every_ > 0: stepped; else smooth over steps_
};

} // namespace noc

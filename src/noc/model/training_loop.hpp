#pragma once
// The loop of every batched trainer (Trainer, NerfTrainer, GaussianTrainer), written once:
// `iterations` steps, a report at every report_every-th step and at the last, timed from the first
// step (what was enqueued before it — the uploads — is finished first and not counted).
#include "noc/export/noc_core_export.h"
#include "noc/runtime/runtime.hpp"

#include <chrono>
#include <functional>
#include <string>

namespace noc {

// Seconds since start() (or construction).
class NOC_CORE_EXPORT TrainingClock {
  public:
    TrainingClock() { start(); }
    void start() { t0_ = std::chrono::steady_clock::now(); }
    double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }

  private:
    std::chrono::steady_clock::time_point t0_;
};

// Finishes the queue (`what` names the work enqueued so far in errors), starts `clock`, then
// runs step(t, reporting) for t = 0 .. iterations - 1, reporting true where the trainer reads
// its losses; after each such step, report(t + 1, clock.elapsed()).
NOC_CORE_EXPORT void run_training_loop(Runtime& runtime, const std::string& what, int iterations,
                                       int report_every, TrainingClock& clock,
                                       const std::function<void(int t, bool reporting)>& step,
                                       const std::function<void(int done, double seconds)>& report);

} // namespace noc

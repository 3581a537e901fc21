#pragma once
// The loop of every batched trainer (Trainer, NerfTrainer, GaussianTrainer), written once:
// `iterations` steps, a report at every report_every-th step and at the last (with an interval,
// sooner: ReportSchedule), timed from the first step (what was enqueued before it — the uploads —
// is finished first and not counted).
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

// Which steps a training loop reports after. Without an interval (interval_s <= 0): every
// report_every-th and the last. With one, also the first (a warm-up that measures the pace), and
// then, at the pace of the steps since the last report, often enough that reports are about
// interval_s apart — never further apart than report_every steps, and at most one a step. A
// report syncs with the device, so its time is the steps' real time: the pace is measured, not
// the host's enqueueing. Pure bookkeeping: the clock's readings come in through reported().
class NOC_CORE_EXPORT ReportSchedule {
  public:
    ReportSchedule(int iterations, int report_every, double interval_s);
    // Whether the loop reports after `done` steps (1 .. iterations).
    bool due(int done) const;
    // A report was made after `done` steps, `elapsed_s` seconds after the first began.
    void reported(int done, double elapsed_s);
    int next() const { return next_; } // the step count of the next report

  private:
    int iterations_, every_;
    double interval_;
    int next_;
    int last_done_ = 0;
    double last_s_ = 0;
};

// Finishes the queue (`what` names the work enqueued so far in errors), starts `clock`, then
// runs step(t, reporting) for t = 0 .. iterations - 1, reporting true where the trainer reads
// its losses (ReportSchedule(iterations, report_every, report_seconds)); after each such step,
// the queue is finished and report(t + 1, clock.elapsed()) is called.
NOC_CORE_EXPORT void run_training_loop(Runtime& runtime, const std::string& what, int iterations,
                                       int report_every, TrainingClock& clock,
                                       const std::function<void(int t, bool reporting)>& step,
                                       const std::function<void(int done, double seconds)>& report,
                                       double report_seconds = 0);

} // namespace noc

#include "noc/model/training_loop.hpp"

#include "noc/runtime/device_memory.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

ReportSchedule::ReportSchedule(int iterations, int report_every, double interval_s)
    : iterations_(iterations), every_(std::max(1, report_every)),
      interval_(interval_s > 0 ? interval_s : 0) {
    // With an interval, the first step is a warm-up: its report measures the pace.
    next_ = std::min(iterations_, interval_ > 0 ? 1 : every_);
}

bool ReportSchedule::due(int done) const {
    return done == iterations_ || done >= next_;
}

void ReportSchedule::reported(int done, double elapsed_s) {
    // The next multiple of report_every, as without an interval.
    int next = (done / every_ + 1) * every_;
    if (interval_ > 0 && done > last_done_) {
        const double pace = std::max(0.0, elapsed_s - last_s_) / double(done - last_done_);
        const double steps = pace > 0 ? std::floor(interval_ / pace) : double(every_);
        next = std::min(next, done + static_cast<int>(std::clamp(steps, 1.0, double(every_))));
    }
    last_done_ = done;
    last_s_ = elapsed_s;
    next_ = std::min(iterations_, next);
}

void run_training_loop(Runtime& rt, const std::string& what, int iterations, int report_every,
                       TrainingClock& clock, const std::function<void(int, bool)>& step,
                       const std::function<void(int, double)>& report, double report_seconds) {
    finish(rt, "uploading " + what); // time the training loop only
    clock.start();
    ReportSchedule schedule(iterations, report_every, report_seconds);
    for (int t = 0; t < iterations; ++t) {
        const bool reporting = schedule.due(t + 1);
        step(t, reporting);
        if (reporting) {
            // The steps' time on the device, not the host's enqueueing: the queue is finished.
            finish(rt, "training with " + what);
            const double seconds = clock.elapsed();
            report(t + 1, seconds);
            schedule.reported(t + 1, seconds);
        }
    }
}

} // namespace noc

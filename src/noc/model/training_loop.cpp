#include "noc/model/training_loop.hpp"

#include "noc/runtime/device_memory.hpp"

namespace noc {

void run_training_loop(Runtime& rt, const std::string& what, int iterations, int report_every,
                       TrainingClock& clock, const std::function<void(int, bool)>& step,
                       const std::function<void(int, double)>& report) {
    finish(rt, "uploading " + what); // time the training loop only
    clock.start();
    for (int t = 0; t < iterations; ++t) {
        const bool reporting = t + 1 == iterations || (t + 1) % report_every == 0;
        step(t, reporting);
        if (reporting) report(t + 1, clock.elapsed());
    }
}

} // namespace noc

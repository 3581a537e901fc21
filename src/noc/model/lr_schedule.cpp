#include "noc/model/lr_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

LrSchedule LrSchedule::stepped(double lr, double factor, int every) {
    return LrSchedule(lr, factor, std::max(1, every), 0);
}

LrSchedule LrSchedule::smooth(double lr, double final_factor, int steps) {
    return LrSchedule(lr, final_factor, 0, steps);
}

double LrSchedule::at(int step) const {
    if (every_ > 0) return lr_ * std::pow(factor_, step / every_);
    return lr_ * std::pow(factor_, double(step) / std::max(1, steps_ - 1));
}

} // namespace noc

#pragma once
// The device time of each kernel name as a table (after pbrt-v4's kernel statistics): what
// `--profile` prints when a command ends, and what a bench can print beside its own figures.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/runtime.hpp"

#include <map>
#include <string>

namespace noc {

// One line per kernel name, the longest total first: launches, total milliseconds, its share of
// all the kernels' time and the mean per launch; then the total. Empty when nothing was recorded.
NOC_CORE_EXPORT std::string launch_time_table(const std::map<std::string, LaunchTime>& times);

} // namespace noc

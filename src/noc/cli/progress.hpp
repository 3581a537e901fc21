#pragma once
// Training progress for the terminal: a redrawn bar when stderr is a terminal, plain lines
// otherwise (logs, CI: at each tenth of a group and at least every `log_every_s` seconds). One
// reporter follows a whole bake, group after group: the plan before any work, the library's
// estimate of the whole bake once the first steps have measured the pace, then the progress.
#include "noc/pipeline/bake.hpp"

#include <string>

namespace noc::cli {

class ProgressReporter {
  public:
    explicit ProgressReporter(std::string font, double log_every_s = 5.0);
    void operator()(const BakeProgress& p);
    void finish();

  private:
    void plan(const BakeProgress& p);
    std::string font_;
    double log_every_s_;
    bool tty_;
    std::uint32_t group_ = ~0u;
    std::string label_;
    int last_decile_ = -1;
    double last_line_s_ = 0;
    int estimates_ = 0; // estimate lines printed
    bool drawn_ = false;
};

std::string format_duration(double seconds);

} // namespace noc::cli

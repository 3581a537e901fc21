#pragma once
// Training progress for the terminal: a redrawn bar when stderr is a terminal, plain periodic
// lines otherwise (logs, CI).
#include "noc/trainer.hpp"

#include <string>

namespace noc::cli {

class ProgressReporter {
  public:
    explicit ProgressReporter(std::string label);
    void operator()(const TrainProgress& p);
    void finish();

  private:
    std::string label_;
    bool tty_;
    int last_decile_ = -1;
    bool drawn_ = false;
};

std::string format_duration(double seconds);

} // namespace noc::cli

#pragma once
// Training progress for the terminal: a redrawn bar when stderr is a terminal, plain periodic
// lines otherwise (logs, CI). One reporter follows a whole bake, group after group.
#include "noc/pipeline/bake.hpp"

#include <string>

namespace noc::cli {

class ProgressReporter {
  public:
    explicit ProgressReporter(std::string font);
    void operator()(const BakeProgress& p);
    void finish();

  private:
    std::string font_;
    bool tty_;
    std::uint32_t group_ = ~0u;
    std::string label_;
    int last_decile_ = -1;
    bool drawn_ = false;
};

std::string format_duration(double seconds);

} // namespace noc::cli

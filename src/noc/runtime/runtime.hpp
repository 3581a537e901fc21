#pragma once
// One OpenCL device opened for work: its context, an in-order profiling queue, and a cache of
// the programs built from embedded kernel sources (each built once per option string). The
// OpenCL objects are reached inside the library through noc/runtime/runtime_cl.hpp; this header
// names no OpenCL type.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/device.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace noc {

namespace detail {
struct RuntimeState;
} // namespace detail

// Time spent in the launches of one kernel name (Runtime::launch_times).
struct NOC_CORE_EXPORT LaunchTime {
    std::size_t launches = 0;
    double seconds = 0; // device time, from the profiling events
};

class NOC_CORE_EXPORT Runtime {
  public:
    // Opens the device chosen by select_device(spec).
    explicit Runtime(const std::string& device_spec = {});

    const DeviceInfo& info() const;

    // Number of programs actually compiled so far (for tests of the cache).
    std::size_t programs_built() const;

    // Launch timing (the launch layer records every launch's event while this is on).
    void record_launch_times(bool on);
    bool recording_launch_times() const;
    // Per kernel name, the launches recorded so far (waits for them).
    std::map<std::string, LaunchTime> launch_times() const;
    // Forgets the launches recorded so far (recording stays as it is).
    void clear_launch_times();

    // The device objects, for noc/runtime/runtime_cl.hpp.
    detail::RuntimeState& state() const { return *state_; }

  private:
    std::shared_ptr<detail::RuntimeState> state_;
};

} // namespace noc

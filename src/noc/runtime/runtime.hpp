#pragma once
// One OpenCL device opened for work: its context, an in-order profiling queue, and a cache of
// the programs built from embedded kernel sources (each built once per option string).
#include "noc/runtime/device.hpp"
#include "noc/runtime/kernel_sources.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace noc {

// Time spent in the launches of one kernel name (Runtime::launch_times).
struct LaunchTime {
    std::size_t launches = 0;
    double seconds = 0; // device time, from the profiling events
};

class Runtime {
  public:
    // Opens the device chosen by select_device(spec).
    explicit Runtime(const std::string& device_spec = {});

    const DeviceInfo& info() const;
    const cl::Device& device() const;
    const cl::Context& context() const;
    cl::CommandQueue& queue() const;

    // Builds (once per Runtime and option string) a program from the host/kernel contract
    // followed by the named library kernel files, then `extra` sources (tests and benchmarks
    // bring their own). Build failures throw ErrorKind::KernelBuild with the build log. The
    // environment variable NOC_CL_BUILD_OPTIONS is appended to every program's options.
    cl::Program program(const std::vector<std::string>& sources, const std::string& options = {},
                        const std::vector<KernelSource>& extra = {});
    // The same for OpenCL C text that is not embedded; `label` names it in errors.
    cl::Program program_from_source(const std::string& label, const std::string& text,
                                    const std::string& options = {});
    // Number of programs actually compiled so far (for tests of the cache).
    std::size_t programs_built() const;

    // Launch timing (the launch layer records every launch's event while this is on).
    void record_launch_times(bool on);
    bool recording_launch_times() const;
    void record_launch(const std::string& kernel, const cl::Event& event);
    // Per kernel name, the launches recorded so far (waits for them).
    std::map<std::string, LaunchTime> launch_times() const;

  private:
    struct State;
    std::shared_ptr<State> state_;
};

} // namespace noc

#pragma once
// The launch layer, part 1: named kernels. A launch sets every argument in one call, enqueues
// the work and hands back its event; while the runtime records launch times the event is kept
// under the kernel's name. Every OpenCL failure here and in device_memory.hpp becomes one
// noc::Error naming the OpenCL call, its error name and what noc was doing, so no other file
// catches cl::Error.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/runtime_cl.hpp"

#include <string>

namespace noc {

// n rounded up to a multiple of `multiple` (> 0), e.g. a global size for a local size.
constexpr std::size_t round_up(std::size_t n, std::size_t multiple) {
    return (n + multiple - 1) / multiple * multiple;
}

// Converts a cl::Error thrown by the C++ bindings into noc::Error (ErrorKind::OpenCL).
[[noreturn]] NOC_CORE_EXPORT void rethrow_cl(const cl::Error& e, const std::string& context);

// Device seconds between an event's start and end (waits for it).
NOC_CORE_EXPORT double event_seconds(const cl::Event& event);

// A launch's work: `global` work-items in work-groups of `local` (cl::NullRange: the device's
// choice).
struct LaunchShape {
    cl::NDRange global;
    cl::NDRange local;
};

class NOC_CORE_EXPORT Kernel {
  public:
    Kernel() = default;
    // Creates kernel `name` of `program`; throws naming it if the program has no such kernel.
    Kernel(Runtime& runtime, const cl::Program& program, const std::string& name);

    const std::string& name() const { return name_; }
    explicit operator bool() const { return runtime_ != nullptr; }
    // What the device says of this kernel: the largest work-group it can launch it in
    // (CL_KERNEL_WORK_GROUP_SIZE) and the __local bytes it uses itself
    // (CL_KERNEL_LOCAL_MEM_SIZE), beside those its arguments ask for.
    std::size_t max_work_group() const;
    std::uint64_t own_local_bytes() const;

    // The launch of `extent` work-items (1 to 3 dimensions; the kernel checks its ids against
    // it) in work-groups of `local`, a launch-table entry (LaunchParams), fitted to this kernel
    // on this device: each side at most the device's CL_DEVICE_MAX_WORK_ITEM_SIZES, then the
    // largest side halved while the group holds more than max_work_group(); the global size is
    // the extent rounded up to whole groups. A local side of 0 (the table's "the device
    // chooses") gives cl::NullRange and the exact extent. For kernels that assume no group
    // size; a kernel that stages a work-group's data in __local sizes it from what it is given.
    LaunchShape shape(const cl::NDRange& extent, const cl::NDRange& local) const;

    // Sets arguments 0, 1, ... to `args` (buffers, images, scalars, cl::Local) and enqueues
    // the kernel over `global` with work-groups of `local` (cl::NullRange: the device's choice).
    template <typename... Args>
    cl::Event launch(const cl::NDRange& global, const cl::NDRange& local, const Args&... args) {
        cl_uint i = 0;
        try {
            (kernel_.setArg(i++, args), ...);
        } catch (const cl::Error& e) {
            fail_argument(i - 1, e);
        }
        return enqueue(global, local);
    }

  private:
    [[noreturn]] void fail_argument(cl_uint index, const cl::Error& e) const;
    cl::Event enqueue(const cl::NDRange& global, const cl::NDRange& local);
    Runtime* runtime_ = nullptr;
    cl::Kernel kernel_;
    std::string name_;
    mutable std::size_t max_group_ = 0; // max_work_group(), once asked
};

} // namespace noc

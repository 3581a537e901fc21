#pragma once
// OpenCL device discovery and selection (SPEC §7), one context and in-order profiling queue
// per Runtime, and a per-context cache of programs built from the embedded kernel sources.
// Nothing here touches OpenCL until a function is called: no static initialisation.
#include <CL/opencl.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace noc {

struct DeviceInfo {
    int index = -1; // position in the global list, across all platforms
    int platform_index = -1;
    std::string platform;
    std::string name;
    std::string vendor;
    std::string version;        // CL_DEVICE_VERSION
    std::string driver_version; // CL_DRIVER_VERSION
    bool is_gpu = false;
    bool is_cpu = false;
    std::uint32_t compute_units = 0;
    std::size_t max_work_group = 0;
    std::uint64_t local_mem = 0;
    std::uint64_t global_mem = 0;
    std::uint64_t max_alloc = 0;
    bool image_support = false;
    std::size_t image2d_max_width = 0;
    std::size_t image2d_max_height = 0;
    std::size_t image_max_array_size = 0;
    std::string type_name() const;
};

// Every device of every platform, in platform order. An ICD with no platforms gives an empty
// list, not an error.
std::vector<DeviceInfo> list_devices();

// Picks a device: `spec` is an index into list_devices() or a case-insensitive substring of
// "<platform> <device>"; empty means $NOC_DEVICE, and if that is unset too, the first GPU,
// else the first CPU device, else the first device. Throws ErrorKind::NoDevice.
DeviceInfo select_device(const std::string& spec = {});

class Runtime {
  public:
    // Opens the device chosen by select_device(spec).
    explicit Runtime(const std::string& device_spec = {});

    const DeviceInfo& info() const;
    const cl::Device& device() const;
    const cl::Context& context() const;
    cl::CommandQueue& queue() const;

    // Builds (once per Runtime and option string) a program from the concatenation of the
    // named embedded kernel files. Build failures throw ErrorKind::KernelBuild with the log.
    cl::Program program(const std::vector<std::string>& sources, const std::string& options = {});
    // The same for OpenCL C text that is not embedded; `label` names it in errors.
    cl::Program program_from_source(const std::string& label, const std::string& text,
                                    const std::string& options = {});
    cl::Kernel kernel(const std::vector<std::string>& sources, const std::string& name,
                      const std::string& options = {});
    // Number of programs actually compiled so far (for tests of the cache).
    std::size_t programs_built() const;

  private:
    struct State;
    std::shared_ptr<State> state_;
};

// Sets consecutive kernel arguments first, first + 1, ... to `args`, in order.
template <typename... Args>
void set_kernel_args(cl::Kernel& kernel, cl_uint first, const Args&... args) {
    cl_uint i = first;
    (kernel.setArg(i++, args), ...);
}

// Converts a cl::Error (thrown by the C++ bindings) into noc::Error with the call and the
// error's name, adding `context` (what noc was doing).
[[noreturn]] void rethrow_cl(const cl::Error& e, const std::string& context);

} // namespace noc

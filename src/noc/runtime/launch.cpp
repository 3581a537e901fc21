#include "noc/runtime/launch.hpp"

#include "noc/runtime/cl_error.hpp"

#include <sstream>

namespace noc {

void rethrow_cl(const cl::Error& e, const std::string& context) {
    throw_cl_error(e.what() ? e.what() : "?", e.err(), context);
}

double event_seconds(const cl::Event& event) {
    try {
        event.wait();
        return 1e-9 * double(event.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                             event.getProfilingInfo<CL_PROFILING_COMMAND_START>());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "reading a launch's profiling times");
    }
}

Kernel::Kernel(Runtime& runtime, const cl::Program& program, const std::string& name)
    : runtime_(&runtime), name_(name) {
    try {
        kernel_ = cl::Kernel(program, name.c_str());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "creating kernel " + name);
    }
}

std::size_t Kernel::max_work_group() const {
    try {
        return kernel_.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(cl_device(*runtime_));
    } catch (const cl::Error& e) {
        rethrow_cl(e, "asking the device for kernel " + name_ + "'s largest work-group");
    }
}

std::uint64_t Kernel::own_local_bytes() const {
    try {
        return kernel_.getWorkGroupInfo<CL_KERNEL_LOCAL_MEM_SIZE>(cl_device(*runtime_));
    } catch (const cl::Error& e) {
        rethrow_cl(e, "asking the device for kernel " + name_ + "'s local memory");
    }
}

void Kernel::fail_argument(cl_uint index, const cl::Error& e) const {
    rethrow_cl(e, "setting argument " + std::to_string(index) + " of kernel " + name_);
}

namespace {
std::string describe(const cl::NDRange& r) {
    if (r.dimensions() == 0) return "auto";
    std::ostringstream o;
    for (cl::size_type d = 0; d < r.dimensions(); ++d)
        o << (d ? "x" : "") << r.get()[d];
    return o.str();
}
} // namespace

cl::Event Kernel::enqueue(const cl::NDRange& global, const cl::NDRange& local) {
    cl::Event event;
    try {
        cl_queue(*runtime_).enqueueNDRangeKernel(kernel_, cl::NullRange, global, local, nullptr,
                                                 &event);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "launching kernel " + name_ + " over " + describe(global) +
                          " in work-groups of " + describe(local));
    }
    record_launch(*runtime_, name_, event);
    return event;
}

} // namespace noc

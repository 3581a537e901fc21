#include "noc/runtime/launch.hpp"

#include "noc/runtime/cl_error.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>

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

LaunchShape Kernel::shape(const cl::NDRange& extent, const cl::NDRange& local) const {
    const cl::size_type dims = extent.dimensions();
    if (dims < 1 || dims > 3 || local.dimensions() != dims)
        throw Error(ErrorKind::InvalidArgument,
                    "kernel " + name_ + ": a launch of " + std::to_string(dims) +
                        " dimensions in work-groups of " + std::to_string(local.dimensions()));
    std::size_t l[3] = {1, 1, 1};
    for (cl::size_type d = 0; d < dims; ++d) {
        l[d] = local.get()[d];
        if (l[d] == 0) return {extent, cl::NullRange};
    }
    const DeviceInfo& info = runtime_->info();
    for (cl::size_type d = 0; d < dims; ++d)
        if (info.max_work_item[d] > 0) l[d] = std::min(l[d], info.max_work_item[d]);
    if (max_group_ == 0) max_group_ = std::max<std::size_t>(max_work_group(), 1);
    while (l[0] * l[1] * l[2] > max_group_) {
        const int d = l[0] >= l[1] && l[0] >= l[2] ? 0 : l[1] >= l[2] ? 1 : 2;
        l[d] = (l[d] + 1) / 2;
    }
    std::size_t g[3];
    for (cl::size_type d = 0; d < dims; ++d)
        g[d] = round_up(extent.get()[d], l[d]);
    if (dims == 1) return {cl::NDRange(g[0]), cl::NDRange(l[0])};
    if (dims == 2) return {cl::NDRange(g[0], g[1]), cl::NDRange(l[0], l[1])};
    return {cl::NDRange(g[0], g[1], g[2]), cl::NDRange(l[0], l[1], l[2])};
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

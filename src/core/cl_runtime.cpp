#include "noc/cl_runtime.hpp"

#include "noc/errors.hpp"
#include "noc/kernel_sources.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <mutex>

namespace noc {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\0' || std::isspace(static_cast<unsigned char>(s.back()))))
        s.pop_back();
    std::size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
        ++i;
    return s.substr(i);
}

struct Enumerated {
    DeviceInfo info;
    cl::Device device;
};

std::vector<Enumerated> enumerate() {
    std::vector<Enumerated> out;
    std::vector<cl::Platform> platforms;
    try {
        cl::Platform::get(&platforms);
    } catch (const cl::Error& e) {
        // The ICD loader reports "no platforms" as an error; that is an empty list to us.
        if (e.err() == CL_PLATFORM_NOT_FOUND_KHR) return out;
        throw;
    }
    if (platforms.empty()) return out;
    int pi = 0;
    for (const cl::Platform& p : platforms) {
        std::vector<cl::Device> devices;
        try {
            p.getDevices(CL_DEVICE_TYPE_ALL, &devices);
        } catch (const cl::Error& e) {
            if (e.err() == CL_DEVICE_NOT_FOUND) {
                ++pi;
                continue;
            }
            rethrow_cl(e, "listing the devices of platform " + std::to_string(pi));
        }
        for (const cl::Device& d : devices) {
            DeviceInfo i;
            i.index = static_cast<int>(out.size());
            i.platform_index = pi;
            i.platform = trim(p.getInfo<CL_PLATFORM_NAME>());
            i.name = trim(d.getInfo<CL_DEVICE_NAME>());
            i.vendor = trim(d.getInfo<CL_DEVICE_VENDOR>());
            i.version = trim(d.getInfo<CL_DEVICE_VERSION>());
            i.driver_version = trim(d.getInfo<CL_DRIVER_VERSION>());
            cl_device_type t = d.getInfo<CL_DEVICE_TYPE>();
            i.is_gpu = (t & CL_DEVICE_TYPE_GPU) != 0;
            i.is_cpu = (t & CL_DEVICE_TYPE_CPU) != 0;
            i.compute_units = d.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
            i.max_work_group = d.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
            i.local_mem = d.getInfo<CL_DEVICE_LOCAL_MEM_SIZE>();
            i.global_mem = d.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
            i.max_alloc = d.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
            i.image_support = d.getInfo<CL_DEVICE_IMAGE_SUPPORT>() == CL_TRUE;
            if (i.image_support) {
                i.image2d_max_width = d.getInfo<CL_DEVICE_IMAGE2D_MAX_WIDTH>();
                i.image2d_max_height = d.getInfo<CL_DEVICE_IMAGE2D_MAX_HEIGHT>();
                // CL_DEVICE_IMAGE_MAX_ARRAY_SIZE exists from OpenCL 1.2 on.
                size_t layers = 0;
                if (clGetDeviceInfo(d(), CL_DEVICE_IMAGE_MAX_ARRAY_SIZE, sizeof(layers), &layers,
                                    nullptr) == CL_SUCCESS)
                    i.image_max_array_size = layers;
            }
            out.push_back({i, d});
        }
        ++pi;
    }
    return out;
}

Enumerated select(const std::string& spec_in) {
    std::vector<Enumerated> all;
    try {
        all = enumerate();
    } catch (const cl::Error& e) {
        rethrow_cl(e, "enumerating OpenCL devices");
    }
    if (all.empty())
        throw Error(ErrorKind::NoDevice,
                    "no OpenCL device found (is an ICD such as pocl-opencl-icd installed?)");
    std::string spec = spec_in;
    std::string source = "--device";
    if (spec.empty()) {
        if (const char* env = std::getenv("NOC_DEVICE")) {
            spec = env;
            source = "NOC_DEVICE";
        }
    }
    spec = trim(spec);
    if (spec.empty()) {
        for (const Enumerated& e : all)
            if (e.info.is_gpu) return e;
        for (const Enumerated& e : all)
            if (e.info.is_cpu) return e;
        return all.front();
    }
    bool numeric =
        std::all_of(spec.begin(), spec.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
    if (numeric) {
        unsigned long idx = std::strtoul(spec.c_str(), nullptr, 10);
        if (idx < all.size()) return all[idx];
        throw Error(ErrorKind::NoDevice, source + " " + spec + ": there are only " +
                                             std::to_string(all.size()) +
                                             " OpenCL devices (see `noc devices`)");
    }
    std::string needle = lower(spec);
    for (const Enumerated& e : all)
        if (lower(e.info.platform + " " + e.info.name).find(needle) != std::string::npos) return e;
    throw Error(ErrorKind::NoDevice,
                source + " '" + spec + "' matches no OpenCL device (see `noc devices`)");
}

} // namespace

std::string DeviceInfo::type_name() const {
    if (is_gpu) return "GPU";
    if (is_cpu) return "CPU";
    return "other";
}

std::vector<DeviceInfo> list_devices() {
    std::vector<DeviceInfo> out;
    try {
        for (Enumerated& e : enumerate())
            out.push_back(e.info);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "enumerating OpenCL devices");
    }
    return out;
}

DeviceInfo select_device(const std::string& spec) {
    return select(spec).info;
}

void rethrow_cl(const cl::Error& e, const std::string& context) {
    throw_cl_error(e.what() ? e.what() : "?", e.err(), context);
}

struct Runtime::State {
    DeviceInfo info;
    cl::Device device;
    cl::Context context;
    cl::CommandQueue queue;
    std::mutex mutex;
    std::map<std::string, cl::Program> programs;
    std::size_t built = 0;
};

Runtime::Runtime(const std::string& device_spec) : state_(std::make_shared<State>()) {
    Enumerated e = select(device_spec);
    state_->info = e.info;
    state_->device = e.device;
    try {
        state_->context = cl::Context(e.device);
        state_->queue = cl::CommandQueue(state_->context, e.device, CL_QUEUE_PROFILING_ENABLE);
    } catch (const cl::Error& err) {
        rethrow_cl(err, "creating a context and queue on " + e.info.name);
    }
}

const DeviceInfo& Runtime::info() const {
    return state_->info;
}
const cl::Device& Runtime::device() const {
    return state_->device;
}
const cl::Context& Runtime::context() const {
    return state_->context;
}
cl::CommandQueue& Runtime::queue() const {
    return state_->queue;
}

std::size_t Runtime::programs_built() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->built;
}

cl::Program Runtime::program(const std::vector<std::string>& sources, const std::string& options) {
    std::string names;
    std::string text;
    for (const std::string& s : sources) {
        names += (names.empty() ? "" : "+") + s;
        text += "// ---- " + s + "\n";
        text += kernel_source(s);
        text += "\n";
    }
    return program_from_source(names, text, options);
}

cl::Program Runtime::program_from_source(const std::string& label, const std::string& text,
                                         const std::string& options) {
    std::string key = text + "\n|" + options;
    std::lock_guard<std::mutex> lock(state_->mutex);
    auto it = state_->programs.find(key);
    if (it != state_->programs.end()) return it->second;
    cl::Program prog;
    try {
        prog = cl::Program(state_->context, text);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "creating program " + label);
    }
    try {
        prog.build({state_->device}, options.c_str());
    } catch (const cl::Error& e) {
        std::string log;
        try {
            log = prog.getBuildInfo<CL_PROGRAM_BUILD_LOG>(state_->device);
        } catch (const cl::Error&) {
            log = "(no build log available)";
        }
        throw Error(ErrorKind::KernelBuild, "building OpenCL program " + label + " for " +
                                                state_->info.name + " failed with " +
                                                cl_error_name(e.err()) + " (options: '" + options +
                                                "'); build log:\n" + trim(log));
    }
    ++state_->built;
    state_->programs.emplace(key, prog);
    return prog;
}

cl::Kernel Runtime::kernel(const std::vector<std::string>& sources, const std::string& name,
                           const std::string& options) {
    cl::Program prog = program(sources, options);
    try {
        return cl::Kernel(prog, name.c_str());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "creating kernel " + name);
    }
}

} // namespace noc

#include "noc/runtime/device.hpp"

#include "noc/runtime/cl_error.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/pocl_cache.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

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
    guard_pocl_cache(); // before PoCL loads: a damaged cache is bypassed, not crashed on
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
            const std::vector<cl::size_type> items = d.getInfo<CL_DEVICE_MAX_WORK_ITEM_SIZES>();
            for (std::size_t k = 0; k < items.size() && k < 3; ++k)
                i.max_work_item[k] = items[k];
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

namespace detail {
cl::Device open_device(const std::string& spec, DeviceInfo& info) {
    Enumerated e = select(spec);
    info = e.info;
    return e.device;
}
} // namespace detail

} // namespace noc

#pragma once
// OpenCL device discovery and selection: every device of every platform, and the choice of
// one by index, name or the NOC_DEVICE variable. Nothing here touches OpenCL until called.
#include "noc/export/noc_core_export.h"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT DeviceInfo {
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
    std::size_t max_work_item[3] = {0, 0, 0}; // CL_DEVICE_MAX_WORK_ITEM_SIZES (0: unknown)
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
NOC_CORE_EXPORT std::vector<DeviceInfo> list_devices();

// Picks a device: `spec` is an index into list_devices() or a case-insensitive substring of
// "<platform> <device>"; empty means $NOC_DEVICE, and if that is unset too, the first GPU,
// else the first CPU device, else the first device. Throws ErrorKind::NoDevice.
NOC_CORE_EXPORT DeviceInfo select_device(const std::string& spec = {});

} // namespace noc

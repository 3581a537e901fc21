#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/runtime/device.hpp"

#include <cstdio>

namespace noc::cli {

int cmd_devices(int argc, char** argv) {
    Args args(argc, argv, 2, {}, {});
    std::vector<DeviceInfo> devices = list_devices();
    if (devices.empty()) {
        std::printf("no OpenCL devices found\n");
        return 1;
    }
    DeviceInfo chosen = select_device();
    int platform = -1;
    for (const DeviceInfo& d : devices) {
        if (d.platform_index != platform) {
            platform = d.platform_index;
            std::printf("platform %d: %s\n", platform, d.platform.c_str());
        }
        std::printf("  [%d]%s %s (%s, %s)\n", d.index, d.index == chosen.index ? "*" : " ",
                    d.name.c_str(), d.type_name().c_str(), d.version.c_str());
        std::printf("       compute units %u, max work-group %zu, local memory %llu KiB, "
                    "global memory %llu MiB, max allocation %llu MiB\n",
                    d.compute_units, d.max_work_group,
                    static_cast<unsigned long long>(d.local_mem / 1024),
                    static_cast<unsigned long long>(d.global_mem >> 20),
                    static_cast<unsigned long long>(d.max_alloc >> 20));
        if (d.image_support)
            std::printf(
                "       images: yes, image2d up to %zux%zu, image2d_array up to %zu layers\n",
                d.image2d_max_width, d.image2d_max_height, d.image_max_array_size);
        else
            std::printf("       images: no\n");
    }
    std::printf("* = the default device (NOC_DEVICE or --device overrides)\n");
    return 0;
}

} // namespace noc::cli

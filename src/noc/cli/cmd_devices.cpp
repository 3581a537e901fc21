// noc devices: the OpenCL platforms and devices, and the one a command would use.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/runtime/device.hpp"

#include <cstdio>
#include <memory>

namespace noc::cli {

namespace {

int list(const std::string& device) {
    std::vector<DeviceInfo> devices = list_devices();
    if (devices.empty()) {
        std::printf("no OpenCL devices found\n");
        return 1;
    }
    DeviceInfo chosen = select_device(device);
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
    std::printf("* = the device a command uses %s\n",
                device.empty() ? "by default (NOC_DEVICE or --device overrides)"
                               : "with this --device");
    return 0;
}

} // namespace

Command devices_command() {
    return {"devices", "list the OpenCL platforms and devices", "",
            [](CLI::App& app) -> std::function<int()> {
                auto device = std::make_shared<std::string>();
                add_device(app, *device);
                return [device] { return list(*device); };
            }};
}

} // namespace noc::cli

// noc::core: the OpenCL runtime, opened on the default device.
#include "common.hpp"
#include "noc/runtime/device.hpp"
#include "noc/runtime/runtime.hpp"

int run(const std::string&, const std::string&, const std::string&) {
    const std::size_t devices = noc::list_devices().size();
    noc::Runtime runtime;
    std::printf("core: %zu devices\n", devices);
    return devices ? 0 : 1;
}

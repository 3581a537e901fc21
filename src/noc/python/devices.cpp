// The module's devices: each opened once for its work, and noc.devices(), the list `noc devices`
// prints.
#include "noc/python/bindings.hpp"
#include "noc/runtime/device.hpp"

#include <map>

namespace noc::python {

Device& device(const std::string& spec) {
    // Never destroyed: OpenCL objects released after the interpreter (and the ICD) shut down
    // can crash at exit.
    static auto* devices = new std::map<std::string, std::unique_ptr<Device>>();
    static auto* guard = new std::mutex();
    std::lock_guard<std::mutex> hold(*guard);
    std::unique_ptr<Device>& d = (*devices)[spec];
    if (!d) d = std::make_unique<Device>(spec);
    return *d;
}

void bind_devices(py::module_& m) {
    m.def(
        "devices",
        []() {
            std::vector<DeviceInfo> found;
            int chosen = -1;
            {
                py::gil_scoped_release release;
                found = list_devices();
                if (!found.empty()) chosen = select_device().index;
            }
            py::list out;
            for (const DeviceInfo& d : found) {
                py::dict e;
                e["index"] = d.index;
                e["platform_index"] = d.platform_index;
                e["platform"] = d.platform;
                e["name"] = d.name;
                e["vendor"] = d.vendor;
                e["version"] = d.version;
                e["driver_version"] = d.driver_version;
                e["type"] = d.type_name();
                e["compute_units"] = d.compute_units;
                e["max_work_group"] = d.max_work_group;
                e["local_mem"] = d.local_mem;
                e["global_mem"] = d.global_mem;
                e["max_alloc"] = d.max_alloc;
                e["image_support"] = d.image_support;
                e["default"] = d.index == chosen;
                out.append(e);
            }
            return out;
        },
        "the OpenCL devices of every platform, as `noc devices` lists them (a dict each; "
        "'default': the one work uses without device=, from NOC_DEVICE or the first GPU); "
        "device= of the other calls takes an 'index' or a part of 'platform name'");
}

} // namespace noc::python

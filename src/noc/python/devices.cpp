#include "noc/python/bindings.hpp"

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

} // namespace noc::python

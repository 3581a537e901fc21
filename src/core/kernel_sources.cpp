#include "noc/kernel_sources.hpp"

#include "noc/errors.hpp"

namespace noc {

const char* kernel_source(const std::string& name) {
    for (const KernelSource* s = kernel_sources_begin(); s != kernel_sources_end(); ++s)
        if (name == s->name) return s->text;
    throw Error(ErrorKind::InvalidArgument, "no embedded kernel source named '" + name + "'");
}

} // namespace noc

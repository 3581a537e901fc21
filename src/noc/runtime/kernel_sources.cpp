#include "noc/runtime/kernel_sources.hpp"

#include "noc/runtime/errors.hpp"

namespace noc {

const char* KernelSourceSet::find(const std::string& name) const {
    for (const KernelSource* s = begin; s != end; ++s)
        if (name == s->name) return s->text;
    throw Error(ErrorKind::InvalidArgument, "no embedded kernel source named '" + name + "'");
}

} // namespace noc

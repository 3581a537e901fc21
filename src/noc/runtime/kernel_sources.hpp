#pragma once
// OpenCL C sources embedded at build time (cmake/embed_kernels.cmake): the library's kernels/
// tree, and separately the test and benchmark kernels of those binaries, so that the
// library's programs never compile code only tests or benchmarks use.
#include "noc/export/noc_core_export.h"

#include <string>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT KernelSource {
    const char* name; // path below its kernels folder, e.g. "sdf/sdf.cl"
    const char* text;
};

struct NOC_CORE_EXPORT KernelSourceSet {
    const KernelSource* begin;
    const KernelSource* end;
    // The text of one source; throws InvalidArgument naming it if the set has none of that name.
    const char* find(const std::string& name) const;
};

// The library's sources: kernels/**/*.cl and the host/kernel contract ("kernel_contract.h").
NOC_CORE_EXPORT KernelSourceSet library_kernel_sources();

} // namespace noc

#pragma once
// OpenCL C sources from kernels/, embedded at build time (see cmake/embed_kernels.cmake).
#include <string>

namespace noc {

struct KernelSource {
    const char* name; // file name, e.g. "sdf.cl"
    const char* text;
};

const KernelSource* kernel_sources_begin();
const KernelSource* kernel_sources_end();

// The text of one embedded kernel file; throws noc::Error if there is none of that name.
const char* kernel_source(const std::string& name);

} // namespace noc

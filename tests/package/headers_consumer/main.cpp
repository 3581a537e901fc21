// The consumer's own OpenCL C++ settings, which differ from the ones noc is built with: version
// 1.2 bindings and no exceptions. noc's headers must not need or change them.
#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#define CL_HPP_TARGET_OPENCL_VERSION 120
#include <CL/opencl.hpp>

#include "all_headers.hpp"

#include <cstdio>
#include <vector>

#ifdef CL_HPP_ENABLE_EXCEPTIONS
#error "a noc header turned on the OpenCL C++ bindings' exceptions"
#endif

int main() {
    std::vector<cl::Platform> platforms;
    cl::Platform::get(&platforms); // the consumer's own bindings
    std::printf("noc %s, %zu devices, %zu OpenCL platforms\n", noc::kVersion,
                noc::list_devices().size(), platforms.size());
    return 0;
}

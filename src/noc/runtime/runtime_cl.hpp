#pragma once
// The OpenCL side of a Runtime, for the library's device code (not installed: programs see
// noc/runtime/runtime.hpp only). Programs are built once per runtime and option string from the
// host/kernel contract followed by the named library kernel files, then `extra` sources (tests
// and benchmarks bring their own).
#include "noc/export/noc_core_export.h"
#include "noc/runtime/kernel_sources.hpp"
#include "noc/runtime/opencl.hpp"
#include "noc/runtime/runtime.hpp"

#include <string>
#include <vector>

namespace noc {

NOC_CORE_EXPORT const cl::Device& cl_device(const Runtime& runtime);
NOC_CORE_EXPORT const cl::Context& cl_context(const Runtime& runtime);
NOC_CORE_EXPORT cl::CommandQueue& cl_queue(const Runtime& runtime);

// Build failures throw ErrorKind::KernelBuild with the build log. The environment variable
// NOC_CL_BUILD_OPTIONS is appended to every program's options.
NOC_CORE_EXPORT cl::Program build_program(Runtime& runtime, const std::vector<std::string>& sources,
                                          const std::string& options = {},
                                          const std::vector<KernelSource>& extra = {});
// The same for OpenCL C text that is not embedded; `label` names it in errors.
NOC_CORE_EXPORT cl::Program build_program_from_source(Runtime& runtime, const std::string& label,
                                                      const std::string& text,
                                                      const std::string& options = {});

// Keeps a launch's event under its kernel name while the runtime records launch times.
NOC_CORE_EXPORT void record_launch(Runtime& runtime, const std::string& kernel,
                                   const cl::Event& event);

namespace detail {
// select_device() together with the OpenCL handle (for Runtime).
NOC_CORE_EXPORT cl::Device open_device(const std::string& spec, DeviceInfo& info);
} // namespace detail

} // namespace noc

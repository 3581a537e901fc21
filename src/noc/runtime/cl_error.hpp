#pragma once
// OpenCL error codes as names, and the one conversion of an OpenCL failure into noc::Error.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/errors.hpp"

#include <string>

namespace noc {

// The symbolic name of an OpenCL error code ("CL_OUT_OF_RESOURCES"), or "CL_ERROR(<code>)".
NOC_CORE_EXPORT std::string cl_error_name(int code);

// Throws ErrorKind::OpenCL: "OpenCL call <call> failed with <name> (<context>)".
[[noreturn]] NOC_CORE_EXPORT void throw_cl_error(const std::string& call, int code,
                                                 const std::string& context = {});

} // namespace noc

#include "noc/errors.hpp"

#include <CL/cl.h>

namespace noc {

const char* error_kind_name(ErrorKind kind) {
    switch (kind) {
    case ErrorKind::InvalidArgument:
        return "invalid argument";
    case ErrorKind::FileNotFound:
        return "file not found";
    case ErrorKind::NotAFont:
        return "not a font";
    case ErrorKind::FaceIndex:
        return "face index out of range";
    case ErrorKind::MissingGlyph:
        return "missing glyph";
    case ErrorKind::FontData:
        return "font data error";
    case ErrorKind::OpenCL:
        return "OpenCL error";
    case ErrorKind::KernelBuild:
        return "kernel build failed";
    case ErrorKind::NoDevice:
        return "no OpenCL device";
    case ErrorKind::Image:
        return "image error";
    case ErrorKind::PackFormat:
        return "bad pack file";
    case ErrorKind::Io:
        return "I/O error";
    }
    return "error";
}

std::string cl_error_name(int code) {
    switch (code) {
#define NOC_CL_CASE(name)                                                                          \
    case name:                                                                                     \
        return #name;
        NOC_CL_CASE(CL_SUCCESS)
        NOC_CL_CASE(CL_DEVICE_NOT_FOUND)
        NOC_CL_CASE(CL_DEVICE_NOT_AVAILABLE)
        NOC_CL_CASE(CL_COMPILER_NOT_AVAILABLE)
        NOC_CL_CASE(CL_MEM_OBJECT_ALLOCATION_FAILURE)
        NOC_CL_CASE(CL_OUT_OF_RESOURCES)
        NOC_CL_CASE(CL_OUT_OF_HOST_MEMORY)
        NOC_CL_CASE(CL_PROFILING_INFO_NOT_AVAILABLE)
        NOC_CL_CASE(CL_MEM_COPY_OVERLAP)
        NOC_CL_CASE(CL_IMAGE_FORMAT_MISMATCH)
        NOC_CL_CASE(CL_IMAGE_FORMAT_NOT_SUPPORTED)
        NOC_CL_CASE(CL_BUILD_PROGRAM_FAILURE)
        NOC_CL_CASE(CL_MAP_FAILURE)
        NOC_CL_CASE(CL_MISALIGNED_SUB_BUFFER_OFFSET)
        NOC_CL_CASE(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST)
        NOC_CL_CASE(CL_COMPILE_PROGRAM_FAILURE)
        NOC_CL_CASE(CL_LINKER_NOT_AVAILABLE)
        NOC_CL_CASE(CL_LINK_PROGRAM_FAILURE)
        NOC_CL_CASE(CL_DEVICE_PARTITION_FAILED)
        NOC_CL_CASE(CL_KERNEL_ARG_INFO_NOT_AVAILABLE)
        NOC_CL_CASE(CL_INVALID_VALUE)
        NOC_CL_CASE(CL_INVALID_DEVICE_TYPE)
        NOC_CL_CASE(CL_INVALID_PLATFORM)
        NOC_CL_CASE(CL_INVALID_DEVICE)
        NOC_CL_CASE(CL_INVALID_CONTEXT)
        NOC_CL_CASE(CL_INVALID_QUEUE_PROPERTIES)
        NOC_CL_CASE(CL_INVALID_COMMAND_QUEUE)
        NOC_CL_CASE(CL_INVALID_HOST_PTR)
        NOC_CL_CASE(CL_INVALID_MEM_OBJECT)
        NOC_CL_CASE(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR)
        NOC_CL_CASE(CL_INVALID_IMAGE_SIZE)
        NOC_CL_CASE(CL_INVALID_SAMPLER)
        NOC_CL_CASE(CL_INVALID_BINARY)
        NOC_CL_CASE(CL_INVALID_BUILD_OPTIONS)
        NOC_CL_CASE(CL_INVALID_PROGRAM)
        NOC_CL_CASE(CL_INVALID_PROGRAM_EXECUTABLE)
        NOC_CL_CASE(CL_INVALID_KERNEL_NAME)
        NOC_CL_CASE(CL_INVALID_KERNEL_DEFINITION)
        NOC_CL_CASE(CL_INVALID_KERNEL)
        NOC_CL_CASE(CL_INVALID_ARG_INDEX)
        NOC_CL_CASE(CL_INVALID_ARG_VALUE)
        NOC_CL_CASE(CL_INVALID_ARG_SIZE)
        NOC_CL_CASE(CL_INVALID_KERNEL_ARGS)
        NOC_CL_CASE(CL_INVALID_WORK_DIMENSION)
        NOC_CL_CASE(CL_INVALID_WORK_GROUP_SIZE)
        NOC_CL_CASE(CL_INVALID_WORK_ITEM_SIZE)
        NOC_CL_CASE(CL_INVALID_GLOBAL_OFFSET)
        NOC_CL_CASE(CL_INVALID_EVENT_WAIT_LIST)
        NOC_CL_CASE(CL_INVALID_EVENT)
        NOC_CL_CASE(CL_INVALID_OPERATION)
        NOC_CL_CASE(CL_INVALID_GL_OBJECT)
        NOC_CL_CASE(CL_INVALID_BUFFER_SIZE)
        NOC_CL_CASE(CL_INVALID_MIP_LEVEL)
        NOC_CL_CASE(CL_INVALID_GLOBAL_WORK_SIZE)
        NOC_CL_CASE(CL_INVALID_PROPERTY)
        NOC_CL_CASE(CL_INVALID_IMAGE_DESCRIPTOR)
        NOC_CL_CASE(CL_INVALID_COMPILER_OPTIONS)
        NOC_CL_CASE(CL_INVALID_LINKER_OPTIONS)
        NOC_CL_CASE(CL_INVALID_DEVICE_PARTITION_COUNT)
        NOC_CL_CASE(CL_INVALID_PIPE_SIZE)
        NOC_CL_CASE(CL_INVALID_DEVICE_QUEUE)
        NOC_CL_CASE(CL_INVALID_SPEC_ID)
        NOC_CL_CASE(CL_MAX_SIZE_RESTRICTION_EXCEEDED)
#undef NOC_CL_CASE
    case -1001:
        return "CL_PLATFORM_NOT_FOUND_KHR";
    default:
        return "CL_ERROR(" + std::to_string(code) + ")";
    }
}

void throw_cl_error(const std::string& call, int code, const std::string& context) {
    std::string msg = "OpenCL call " + call + " failed with " + cl_error_name(code);
    if (!context.empty()) msg += " (" + context + ")";
    throw Error(ErrorKind::OpenCL, msg);
}

} // namespace noc

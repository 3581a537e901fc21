// The C API's versions, status names, error messages, memory and device contexts.
#include "noc/capi/capi_call.hpp"
#include "noc/capi/capi_handles.hpp"

#include <cstdlib>
#include <string>

extern "C" {

const char* noc_version(void) {
    return NOC_VERSION_STRING;
}

const char* noc_status_name(noc_status status) {
    switch (noc::capi::c_enum_value(status)) {
    case NOC_OK:
        return "ok";
    case NOC_ERROR_INVALID_ARGUMENT:
        return "invalid argument";
    case NOC_ERROR_FILE_NOT_FOUND:
        return "file not found";
    case NOC_ERROR_NOT_A_FONT:
        return "not a font";
    case NOC_ERROR_FACE_INDEX:
        return "face index out of range";
    case NOC_ERROR_MISSING_GLYPH:
        return "missing glyph";
    case NOC_ERROR_FONT_DATA:
        return "font data error";
    case NOC_ERROR_OPENCL:
        return "OpenCL error";
    case NOC_ERROR_KERNEL_BUILD:
        return "kernel build failed";
    case NOC_ERROR_NO_DEVICE:
        return "no device";
    case NOC_ERROR_IMAGE:
        return "image error";
    case NOC_ERROR_PACK_FORMAT:
        return "bad pack file";
    case NOC_ERROR_IO:
        return "I/O error";
    case NOC_ERROR_BUFFER_TOO_SMALL:
        return "buffer too small";
    case NOC_ERROR_OUT_OF_MEMORY:
        return "out of memory";
    case NOC_ERROR_INTERNAL:
        return "internal error";
    case NOC_ERROR_CANCELLED:
        return "cancelled";
    }
    return "unknown status";
}

// noc_last_error: capi_call.cpp, beside the message it returns.

void noc_free(void* memory) {
    std::free(memory);
}

noc_status noc_context_create(const char* device, noc_context** out) {
    return noc::capi::guarded("noc_context_create", [&] {
        noc::capi::require(out, "out");
        *out = nullptr;
        const std::string spec = device ? noc::capi::string_arg(device, "device") : std::string();
        *out = new noc_context{noc::Runtime(spec)};
        return NOC_OK;
    });
}

void noc_context_destroy(noc_context* context) {
    delete context; // ~Runtime releases OpenCL objects and does not throw
}

noc_status noc_context_device_name(const noc_context* context, const char** name) {
    return noc::capi::guarded("noc_context_device_name", [&] {
        noc::capi::require(context, "context");
        noc::capi::require(name, "name");
        *name = context->runtime.info().name.c_str();
        return NOC_OK;
    });
}

} // extern "C"

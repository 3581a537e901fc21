#include "noc/capi/capi_call.hpp"

#include "noc/runtime/errors.hpp"

#include <cstring>
#include <new>

namespace noc::capi {

thread_local std::string last_error; // the calling thread's message, noc_last_error()

namespace {

// A caller's buffer too small: a C API status of its own, not one of noc::ErrorKind.
struct BufferTooSmall : std::runtime_error {
    using std::runtime_error::runtime_error;
};

noc_status status_of(ErrorKind kind) {
    switch (kind) {
    case ErrorKind::InvalidArgument:
        return NOC_ERROR_INVALID_ARGUMENT;
    case ErrorKind::FileNotFound:
        return NOC_ERROR_FILE_NOT_FOUND;
    case ErrorKind::NotAFont:
        return NOC_ERROR_NOT_A_FONT;
    case ErrorKind::FaceIndex:
        return NOC_ERROR_FACE_INDEX;
    case ErrorKind::MissingGlyph:
        return NOC_ERROR_MISSING_GLYPH;
    case ErrorKind::FontData:
        return NOC_ERROR_FONT_DATA;
    case ErrorKind::OpenCL:
        return NOC_ERROR_OPENCL;
    case ErrorKind::KernelBuild:
        return NOC_ERROR_KERNEL_BUILD;
    case ErrorKind::NoDevice:
        return NOC_ERROR_NO_DEVICE;
    case ErrorKind::Image:
        return NOC_ERROR_IMAGE;
    case ErrorKind::PackFormat:
        return NOC_ERROR_PACK_FORMAT;
    case ErrorKind::Io:
        return NOC_ERROR_IO;
    }
    return NOC_ERROR_INTERNAL;
}

noc_status keep(noc_status status, const char* function, const char* message) noexcept {
    try {
        last_error = std::string(function) + ": " + message;
    } catch (...) {
        last_error.clear(); // no memory for the message: the status alone
    }
    return status;
}

} // namespace

void clear_error() noexcept {
    last_error.clear();
}

noc_status current_exception_status(const char* function) noexcept {
    try {
        throw;
    } catch (const Error& e) {
        return keep(status_of(e.kind()), function, e.what());
    } catch (const Cancelled& e) {
        return keep(NOC_ERROR_CANCELLED, function, e.what());
    } catch (const BufferTooSmall& e) {
        return keep(NOC_ERROR_BUFFER_TOO_SMALL, function, e.what());
    } catch (const std::bad_alloc&) {
        return keep(NOC_ERROR_OUT_OF_MEMORY, function, "out of memory");
    } catch (const std::exception& e) {
        return keep(NOC_ERROR_INTERNAL, function, e.what());
    } catch (...) {
        return keep(NOC_ERROR_INTERNAL, function, "unknown exception");
    }
}

void require(const void* p, const char* what) {
    if (!p) throw Error(ErrorKind::InvalidArgument, std::string(what) + " is NULL");
}

std::string string_arg(const char* s, const char* what) {
    require(s, what);
    // Bounded: a string without its NUL is not read past the limit.
    const void* end = std::memchr(s, '\0', std::size_t(NOC_MAX_STRING_BYTES) + 1);
    if (!end)
        throw Error(ErrorKind::InvalidArgument, std::string(what) + " is longer than " +
                                                    std::to_string(NOC_MAX_STRING_BYTES) +
                                                    " bytes");
    return std::string(s, static_cast<const char*>(end));
}

void require_capacity(std::size_t capacity, std::size_t needed, const char* what) {
    if (capacity < needed)
        throw BufferTooSmall(std::string(what) + " holds " + std::to_string(capacity) +
                             ", the result needs " + std::to_string(needed));
}

} // namespace noc::capi

extern "C" const char* noc_last_error(void) {
    return noc::capi::last_error.c_str();
}

#pragma once
// The C API's boundary: every entry point runs its body through guarded(), which catches every
// exception and turns it into a noc_status, keeping its message (prefixed with the entry point)
// for noc_last_error() on the calling thread.
#include "noc/capi/noc_c.h"

#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

namespace noc::capi {

// The status and message of the exception being handled (call inside a catch block only).
noc_status current_exception_status(const char* function) noexcept;
void clear_error() noexcept;

template <class Body> noc_status guarded(const char* function, Body&& body) noexcept {
    try {
        clear_error();
        return body();
    } catch (...) {
        return current_exception_status(function);
    }
}

// The int a C caller passed for an enum. C allows any int there, but C++ gives an enum without
// a fixed type only the range of its enumerators' bits, so the bytes are read, not the enum.
template <class Enum> int c_enum_value(const Enum& e) {
    static_assert(sizeof(Enum) == sizeof(int), "a C enum is an int");
    int v = 0;
    std::memcpy(&v, &e, sizeof v);
    return v;
}

// A caller's callback asked the work to stop: NOC_ERROR_CANCELLED with this message.
struct Cancelled : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws InvalidArgument naming `what` when `p` is NULL.
void require(const void* p, const char* what);
// A NUL-terminated argument as a string: NULL and strings longer than NOC_MAX_STRING_BYTES are
// refused, naming `what`.
std::string string_arg(const char* s, const char* what);
// Throws BufferTooSmall (NOC_ERROR_BUFFER_TOO_SMALL) when `capacity` < `needed`.
void require_capacity(std::size_t capacity, std::size_t needed, const char* what);

} // namespace noc::capi

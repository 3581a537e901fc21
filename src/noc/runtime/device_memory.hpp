#pragma once
// The launch layer, part 2: device buffers and images, created, filled, read and written with
// errors that name what they hold. Transfers are blocking unless a function says otherwise.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/runtime_cl.hpp"

#include <string>
#include <vector>

namespace noc {

enum class Access { ReadOnly, WriteOnly, ReadWrite };

// An uninitialised buffer of `bytes` (at least one byte: OpenCL has no empty buffers).
NOC_CORE_EXPORT cl::Buffer device_buffer(Runtime& rt, std::size_t bytes, const std::string& what,
                                         Access access = Access::ReadWrite);
// A buffer holding a copy of `bytes` bytes at `data` (copied at creation).
NOC_CORE_EXPORT cl::Buffer upload_bytes(Runtime& rt, const void* data, std::size_t bytes,
                                        const std::string& what, Access access = Access::ReadOnly);
template <typename T>
cl::Buffer upload(Runtime& rt, const std::vector<T>& host, const std::string& what,
                  Access access = Access::ReadOnly) {
    if (host.empty()) return device_buffer(rt, sizeof(T), what, access);
    return upload_bytes(rt, host.data(), host.size() * sizeof(T), what, access);
}

// Reads `bytes` from `offset`; with blocking = false the caller waits (finish) before use.
NOC_CORE_EXPORT void download_bytes(Runtime& rt, const cl::Buffer& buffer, std::size_t offset,
                                    std::size_t bytes, void* out, const std::string& what,
                                    bool blocking = true);
template <typename T>
std::vector<T> download(Runtime& rt, const cl::Buffer& buffer, std::size_t count,
                        const std::string& what, std::size_t first = 0) {
    std::vector<T> out(count);
    if (count) download_bytes(rt, buffer, first * sizeof(T), count * sizeof(T), out.data(), what);
    return out;
}
NOC_CORE_EXPORT void write_bytes(Runtime& rt, const cl::Buffer& buffer, std::size_t offset,
                                 std::size_t bytes, const void* data, const std::string& what);
NOC_CORE_EXPORT void fill_zero(Runtime& rt, const cl::Buffer& buffer, std::size_t bytes,
                               const std::string& what);
NOC_CORE_EXPORT void copy_bytes(Runtime& rt, const cl::Buffer& from, std::size_t from_offset,
                                const cl::Buffer& to, std::size_t to_offset, std::size_t bytes,
                                const std::string& what);
// Waits for everything enqueued so far.
NOC_CORE_EXPORT void finish(Runtime& rt, const std::string& what);

// Single-channel float images (CL_R, CL_FLOAT) and RGBA8 frames; `host` (optional) is copied.
NOC_CORE_EXPORT cl::Image2D device_image2d(Runtime& rt, const cl::ImageFormat& format,
                                           std::size_t width, std::size_t height,
                                           const std::string& what, Access access,
                                           const void* host = nullptr);
NOC_CORE_EXPORT cl::Image2DArray device_image2d_array(Runtime& rt, const cl::ImageFormat& format,
                                                      std::size_t layers, std::size_t width,
                                                      std::size_t height, const std::string& what,
                                                      Access access, const void* host = nullptr);
// One layer (or the whole image2d with layer 0) as tightly packed rows.
NOC_CORE_EXPORT void read_image_layer(Runtime& rt, const cl::Image& image, std::size_t layer,
                                      std::size_t width, std::size_t height, void* out,
                                      const std::string& what, bool blocking = true);
NOC_CORE_EXPORT void write_image_layer(Runtime& rt, const cl::Image& image, std::size_t layer,
                                       std::size_t width, std::size_t height, const void* data,
                                       const std::string& what);
NOC_CORE_EXPORT void copy_image_layer(Runtime& rt, const cl::Image& from, std::size_t from_layer,
                                      const cl::Image& to, std::size_t to_layer, std::size_t width,
                                      std::size_t height, const std::string& what);

} // namespace noc

#include "noc/runtime/device_memory.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"

namespace noc {

namespace {

cl_mem_flags flags(Access a) {
    switch (a) {
    case Access::ReadOnly:
        return CL_MEM_READ_ONLY;
    case Access::WriteOnly:
        return CL_MEM_WRITE_ONLY;
    case Access::ReadWrite:
        return CL_MEM_READ_WRITE;
    }
    return CL_MEM_READ_WRITE;
}

std::string mib(std::size_t bytes) {
    return std::to_string((bytes + (1 << 19)) >> 20) + " MiB";
}

cl::array<cl::size_type, 3> origin(std::size_t layer) {
    return {0, 0, layer};
}
cl::array<cl::size_type, 3> region(std::size_t w, std::size_t h) {
    return {w, h, 1};
}

} // namespace

// OpenCL implementations may abort rather than fail on an impossible request (PoCL asserts
// under an address-space limit), so requests past the device's limits are refused first.
void check_allocation(Runtime& rt, std::size_t bytes, const std::string& what) {
    const DeviceInfo& d = rt.info();
    if (bytes > d.max_alloc || bytes > d.global_mem)
        throw Error(ErrorKind::OpenCL, "out of device memory allocating " + what + ": " +
                                           mib(bytes) + " exceed the largest allocation of " +
                                           d.name + " (" + mib(d.max_alloc) + ")");
}

cl::Buffer device_buffer(Runtime& rt, std::size_t bytes, const std::string& what, Access a) {
    check_allocation(rt, bytes, what);
    try {
        return cl::Buffer(cl_context(rt), flags(a), bytes > 0 ? bytes : 1);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "allocating " + what + " (" + std::to_string(bytes) + " bytes)");
    }
}

cl::Buffer upload_bytes(Runtime& rt, const void* data, std::size_t bytes, const std::string& what,
                        Access a) {
    if (bytes == 0) return device_buffer(rt, 1, what, a);
    check_allocation(rt, bytes, what);
    try {
        return cl::Buffer(cl_context(rt), flags(a) | CL_MEM_COPY_HOST_PTR, bytes,
                          const_cast<void*>(data));
    } catch (const cl::Error& e) {
        rethrow_cl(e, "uploading " + what + " (" + mib(bytes) + ")");
    }
}

void download_bytes(Runtime& rt, const cl::Buffer& b, std::size_t offset, std::size_t bytes,
                    void* out, const std::string& what, bool blocking) {
    try {
        cl_queue(rt).enqueueReadBuffer(b, blocking ? CL_TRUE : CL_FALSE, offset, bytes, out);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "reading " + what);
    }
}

void write_bytes(Runtime& rt, const cl::Buffer& b, std::size_t offset, std::size_t bytes,
                 const void* data, const std::string& what) {
    try {
        cl_queue(rt).enqueueWriteBuffer(b, CL_TRUE, offset, bytes, data);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "writing " + what);
    }
}

void fill_zero(Runtime& rt, const cl::Buffer& b, std::size_t bytes, const std::string& what) {
    try {
        cl_queue(rt).enqueueFillBuffer(b, cl_uint(0), 0, bytes);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "clearing " + what);
    }
}

void copy_bytes(Runtime& rt, const cl::Buffer& from, std::size_t from_offset, const cl::Buffer& to,
                std::size_t to_offset, std::size_t bytes, const std::string& what) {
    try {
        cl_queue(rt).enqueueCopyBuffer(from, to, from_offset, to_offset, bytes);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "copying " + what);
    }
}

void finish(Runtime& rt, const std::string& what) {
    try {
        cl_queue(rt).finish();
    } catch (const cl::Error& e) {
        rethrow_cl(e, "waiting for " + what);
    }
}

cl::Image2D device_image2d(Runtime& rt, const cl::ImageFormat& format, std::size_t w, std::size_t h,
                           const std::string& what, Access a, const void* host) {
    check_allocation(rt, w * h * 16, what); // at most 16 bytes a pixel
    try {
        return cl::Image2D(cl_context(rt), flags(a) | (host ? CL_MEM_COPY_HOST_PTR : 0), format, w,
                           h, 0, const_cast<void*>(host));
    } catch (const cl::Error& e) {
        rethrow_cl(e, "allocating " + what + " (image2d " + std::to_string(w) + "x" +
                          std::to_string(h) + ")");
    }
}

cl::Image2DArray device_image2d_array(Runtime& rt, const cl::ImageFormat& format,
                                      std::size_t layers, std::size_t w, std::size_t h,
                                      const std::string& what, Access a, const void* host) {
    check_allocation(rt, layers * w * h * 4, what); // CL_R / CL_FLOAT pages
    try {
        return cl::Image2DArray(cl_context(rt), flags(a) | (host ? CL_MEM_COPY_HOST_PTR : 0),
                                format, layers, w, h, 0, 0, const_cast<void*>(host));
    } catch (const cl::Error& e) {
        rethrow_cl(e, "allocating " + what + " (image2d_array of " + std::to_string(layers) +
                          " layers of " + std::to_string(w) + "x" + std::to_string(h) + ")");
    }
}

void read_image_layer(Runtime& rt, const cl::Image& image, std::size_t layer, std::size_t w,
                      std::size_t h, void* out, const std::string& what, bool blocking) {
    try {
        cl_queue(rt).enqueueReadImage(image, blocking ? CL_TRUE : CL_FALSE, origin(layer),
                                      region(w, h), 0, 0, out);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "reading " + what);
    }
}

void write_image_layer(Runtime& rt, const cl::Image& image, std::size_t layer, std::size_t w,
                       std::size_t h, const void* data, const std::string& what) {
    try {
        cl_queue(rt).enqueueWriteImage(image, CL_TRUE, origin(layer), region(w, h), 0, 0,
                                       const_cast<void*>(data));
    } catch (const cl::Error& e) {
        rethrow_cl(e, "writing " + what);
    }
}

void copy_image_layer(Runtime& rt, const cl::Image& from, std::size_t from_layer,
                      const cl::Image& to, std::size_t to_layer, std::size_t w, std::size_t h,
                      const std::string& what) {
    try {
        cl_queue(rt).enqueueCopyImage(from, to, origin(from_layer), origin(to_layer), region(w, h));
    } catch (const cl::Error& e) {
        rethrow_cl(e, "copying " + what);
    }
}

} // namespace noc

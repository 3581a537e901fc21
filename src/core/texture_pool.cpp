#include "noc/texture_pool.hpp"

#include "noc/errors.hpp"

#include <algorithm>

namespace noc {

const char* pool_backend_name(PoolBackend b) {
    return b == PoolBackend::Image ? "image" : "buffer";
}

PoolBackend default_pool_backend(const DeviceInfo& d) {
    return d.is_gpu && d.image_support && d.image_max_array_size > 0 ? PoolBackend::Image
                                                                     : PoolBackend::Buffer;
}

PoolBackend parse_pool_backend(const std::string& name, const DeviceInfo& d) {
    if (name.empty() || name == "auto") return default_pool_backend(d);
    if (name == "image") return PoolBackend::Image;
    if (name == "buffer") return PoolBackend::Buffer;
    throw Error(ErrorKind::InvalidArgument,
                "texture pool backend '" + name + "': expected image, buffer or auto");
}

TexturePool::TexturePool(Runtime& rt, int size, PoolBackend backend, std::uint32_t slots)
    : runtime_(&rt), size_(size), backend_(backend) {
    const DeviceInfo& d = rt.info();
    if (size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument, "texture pool: size out of range");
    if (backend == PoolBackend::Image && (!d.image_support || d.image_max_array_size == 0))
        throw Error(ErrorKind::InvalidArgument,
                    "texture pool: device " + d.name + " has no image2d_array support");
    if (backend == PoolBackend::Image && (static_cast<std::size_t>(size) > d.image2d_max_width ||
                                          static_cast<std::size_t>(size) > d.image2d_max_height))
        throw Error(ErrorKind::InvalidArgument,
                    "texture pool: size exceeds the device's image limit");
    std::uint64_t limit = backend == PoolBackend::Image
                              ? std::min<std::uint64_t>(d.image_max_array_size, 2048)
                              : 2048;
    if (slots == 0) slots = static_cast<std::uint32_t>(limit);
    slots = static_cast<std::uint32_t>(std::min<std::uint64_t>(slots, limit));
    std::uint64_t per = std::uint64_t(size) * size * 4;
    slots = static_cast<std::uint32_t>(
        std::min<std::uint64_t>(slots, std::max<std::uint64_t>(1, d.max_alloc / per)));
    slots_per_page_ = std::max<std::uint32_t>(slots, 1);
}

std::size_t TexturePool::bytes() const {
    return pages() * std::size_t(slots_per_page_) * size_ * size_ * 4;
}

void TexturePool::add_page() {
    try {
        if (backend_ == PoolBackend::Image)
            images_.emplace_back(runtime_->context(), CL_MEM_READ_WRITE,
                                 cl::ImageFormat(CL_R, CL_FLOAT), slots_per_page_, size_, size_, 0,
                                 0);
        else
            buffers_.emplace_back(runtime_->context(), CL_MEM_READ_WRITE,
                                  std::size_t(slots_per_page_) * size_ * size_ * 4);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "allocating texture pool page " + std::to_string(pages()) + " (" +
                          std::to_string(slots_per_page_) + " slots of " + std::to_string(size_) +
                          "^2)");
    }
}

std::vector<PoolSlot> TexturePool::allocate(std::uint32_t count) {
    std::vector<PoolSlot> out;
    out.reserve(count);
    for (std::uint32_t i = 0; i < count; ++i, ++used_) {
        PoolSlot s{static_cast<std::uint32_t>(used_ / slots_per_page_),
                   static_cast<std::uint32_t>(used_ % slots_per_page_)};
        while (s.page >= pages())
            add_page();
        out.push_back(s);
    }
    return out;
}

const cl::Image2DArray& TexturePool::image_page(std::size_t page) const {
    if (backend_ != PoolBackend::Image || page >= images_.size())
        throw Error(ErrorKind::InvalidArgument,
                    "texture pool: no image page " + std::to_string(page));
    return images_[page];
}

const cl::Buffer& TexturePool::buffer_page(std::size_t page) const {
    if (backend_ != PoolBackend::Buffer || page >= buffers_.size())
        throw Error(ErrorKind::InvalidArgument,
                    "texture pool: no buffer page " + std::to_string(page));
    return buffers_[page];
}

std::vector<float> TexturePool::read(PoolSlot s) const {
    return read(std::vector<PoolSlot>{s});
}

std::vector<float> TexturePool::read(const std::vector<PoolSlot>& slots) const {
    const std::size_t n = std::size_t(size_) * size_;
    std::vector<float> out(n * slots.size());
    std::size_t i = 0;
    try {
        // Every read enqueued without blocking, then one wait.
        for (; i < slots.size(); ++i) {
            const PoolSlot& s = slots[i];
            float* dst = out.data() + i * n;
            if (backend_ == PoolBackend::Image) {
                cl::array<cl::size_type, 3> origin{0, 0, s.slot},
                    region{cl::size_type(size_), cl::size_type(size_), 1};
                runtime_->queue().enqueueReadImage(image_page(s.page), CL_FALSE, origin, region, 0,
                                                   0, dst);
            } else {
                runtime_->queue().enqueueReadBuffer(buffer_page(s.page), CL_FALSE,
                                                    std::size_t(s.slot) * n * 4, n * 4, dst);
            }
        }
        runtime_->queue().finish();
    } catch (const cl::Error& e) {
        std::string what = i < slots.size() ? "slot " + std::to_string(slots[i].page) + ":" +
                                                  std::to_string(slots[i].slot)
                                            : std::to_string(slots.size()) + " slots";
        rethrow_cl(e, "reading texture pool " + what);
    }
    return out;
}

} // namespace noc

namespace noc {

void TexturePool::write(PoolSlot s, const std::vector<float>& tex) {
    if (tex.size() != std::size_t(size_) * size_)
        throw Error(ErrorKind::InvalidArgument,
                    "texture pool: write of a texture of the wrong size");
    try {
        if (backend_ == PoolBackend::Image) {
            cl::array<cl::size_type, 3> origin{0, 0, s.slot},
                region{cl::size_type(size_), cl::size_type(size_), 1};
            runtime_->queue().enqueueWriteImage(image_page(s.page), CL_TRUE, origin, region, 0, 0,
                                                tex.data());
        } else {
            runtime_->queue().enqueueWriteBuffer(buffer_page(s.page), CL_TRUE,
                                                 std::size_t(s.slot) * tex.size() * 4,
                                                 tex.size() * 4, tex.data());
        }
    } catch (const cl::Error& e) {
        rethrow_cl(e, "writing texture pool slot " + std::to_string(s.page) + ":" +
                          std::to_string(s.slot));
    }
}

} // namespace noc

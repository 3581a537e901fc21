#include "noc/inference/texture_pool.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

#include <algorithm>

namespace noc {

namespace {
const cl::ImageFormat kTexelFormat(CL_R, CL_FLOAT);
}

const char* pool_backend_name(PoolBackend b) {
    return b == PoolBackend::Image ? "image" : "buffer";
}

PoolBackend default_pool_backend(const DeviceInfo& d) {
    return launch_params(d).pool_images && d.image_support && d.image_max_array_size > 0
               ? PoolBackend::Image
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
    std::size_t slots = 0;
    for (std::uint32_t c : capacity_)
        slots += c;
    return slots * size_ * size_ * 4;
}

void TexturePool::add_page(std::uint32_t slots) {
    std::string what = "texture pool page " + std::to_string(pages()) + " (" +
                       std::to_string(slots) + " slots of " + std::to_string(size_) + "^2)";
    if (backend_ == PoolBackend::Image)
        images_.push_back(device_image2d_array(*runtime_, kTexelFormat, slots, size_, size_, what,
                                               Access::ReadWrite));
    else
        buffers_.push_back(device_buffer(*runtime_, std::size_t(slots) * size_ * size_ * 4, what));
    capacity_.push_back(slots);
    used_in_last_ = 0;
}

std::vector<PoolSlot> TexturePool::allocate(std::uint32_t count) {
    std::vector<PoolSlot> out;
    out.reserve(count);
    for (std::uint32_t left = count; left > 0;) {
        if (capacity_.empty() || used_in_last_ == capacity_.back())
            add_page(std::min(left, slots_per_page_));
        std::uint32_t page = static_cast<std::uint32_t>(capacity_.size() - 1);
        std::uint32_t take = std::min(left, capacity_.back() - used_in_last_);
        for (std::uint32_t k = 0; k < take; ++k)
            out.push_back({page, used_in_last_ + k});
        used_in_last_ += take;
        left -= take;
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

std::string TexturePool::slot_name(PoolSlot s) const {
    return "texture pool slot " + std::to_string(s.page) + ":" + std::to_string(s.slot);
}

std::vector<float> TexturePool::read(PoolSlot s) const {
    return read(std::vector<PoolSlot>{s});
}

std::vector<float> TexturePool::read(const std::vector<PoolSlot>& slots) const {
    const std::size_t n = std::size_t(size_) * size_;
    std::vector<float> out(n * slots.size());
    // Every read enqueued without blocking, then one wait.
    for (std::size_t i = 0; i < slots.size(); ++i) {
        const PoolSlot& s = slots[i];
        float* dst = out.data() + i * n;
        if (backend_ == PoolBackend::Image)
            read_image_layer(*runtime_, image_page(s.page), s.slot, size_, size_, dst, slot_name(s),
                             false);
        else
            download_bytes(*runtime_, buffer_page(s.page), std::size_t(s.slot) * n * 4, n * 4, dst,
                           slot_name(s), false);
    }
    finish(*runtime_, "reading " + std::to_string(slots.size()) + " texture pool slots");
    return out;
}

void TexturePool::write(PoolSlot s, const std::vector<float>& tex) {
    if (tex.size() != std::size_t(size_) * size_)
        throw Error(ErrorKind::InvalidArgument,
                    "texture pool: write of a texture of the wrong size");
    if (backend_ == PoolBackend::Image)
        write_image_layer(*runtime_, image_page(s.page), s.slot, size_, size_, tex.data(),
                          slot_name(s));
    else
        write_bytes(*runtime_, buffer_page(s.page), std::size_t(s.slot) * tex.size() * 4,
                    tex.size() * 4, tex.data(), slot_name(s));
}

void TexturePool::copy(PoolSlot from, TexturePool& target, PoolSlot to) const {
    if (target.size_ != size_ || target.backend_ != backend_)
        throw Error(ErrorKind::InvalidArgument,
                    "texture pool: copy between pools of different sizes or backends");
    std::string what = slot_name(from) + " to " + target.slot_name(to);
    const std::size_t n = std::size_t(size_) * size_ * 4;
    if (backend_ == PoolBackend::Image)
        copy_image_layer(*runtime_, image_page(from.page), from.slot, target.image_page(to.page),
                         to.slot, size_, size_, what);
    else
        copy_bytes(*runtime_, buffer_page(from.page), from.slot * n, target.buffer_page(to.page),
                   to.slot * n, n, what);
}

} // namespace noc

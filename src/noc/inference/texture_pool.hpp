#pragma once
// The texture pool (docs/design.md, "Texture pool"): pages of S×S single-channel float
// textures, each allocated when slots are asked for and no larger than what was asked (up to
// slots_per_page); each glyph owns a (page, slot). Two backends
// behind one interface:
//  - Image:  each page is an image2d_array_t (CL_R, CL_FLOAT), slot = layer, sampled by the
//            hardware (the default where runtime/launch_params.hpp says so: GPUs);
//  - Buffer: each page is a float buffer of slots×S×S, sampled with manual bilinear (the
//            default on CPU devices, where PoCL emulates images ~10× slower).
#include "noc/export/noc_core_export.h"
#include "noc/inference/pool_backend.hpp"
#include "noc/runtime/runtime_cl.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT PoolSlot {
    std::uint32_t page = 0, slot = 0;
};

class NOC_CORE_EXPORT TexturePool {
  public:
    // slots_per_page 0: the device's image-array limit for images (≤ 2048), 2048 for buffers;
    // always capped so a page fits the device's largest allocation. Nothing is allocated here.
    TexturePool(Runtime& runtime, int size, PoolBackend backend, std::uint32_t slots_per_page = 0);

    int size() const { return size_; }
    PoolBackend backend() const { return backend_; }
    std::uint32_t slots_per_page() const { return slots_per_page_; }
    std::size_t pages() const {
        return backend_ == PoolBackend::Image ? images_.size() : buffers_.size();
    }
    std::size_t bytes() const;
    // Slots of page p (at most slots_per_page()).
    std::uint32_t page_slots(std::size_t page) const { return capacity_.at(page); }

    // Assigns the next `count` slots: the last page's free slots, then new pages, each as
    // large as the slots still asked for (throws ErrorKind::OpenCL naming the page when the
    // device cannot hold it).
    std::vector<PoolSlot> allocate(std::uint32_t count);

    const cl::Image2DArray& image_page(std::size_t page) const;
    const cl::Buffer& buffer_page(std::size_t page) const;

    // One texture, S×S floats, top row first (a blocking read; for tests and file output).
    std::vector<float> read(PoolSlot slot) const;
    // Several textures back to back, in the order of `slots`, with one wait for all.
    std::vector<float> read(const std::vector<PoolSlot>& slots) const;
    // Uploads one texture into a slot (references, edits); blocking.
    void write(PoolSlot slot, const std::vector<float>& texture);
    // Copies the texture of slot `from` into slot `to` of `target` (a pool of the same size
    // and backend) on the device.
    void copy(PoolSlot from, TexturePool& target, PoolSlot to) const;

  private:
    void add_page(std::uint32_t slots);
    std::string slot_name(PoolSlot s) const;
    Runtime* runtime_;
    int size_;
    PoolBackend backend_;
    std::uint32_t slots_per_page_;
    std::uint32_t used_in_last_ = 0;      // slots taken on the last page
    std::vector<std::uint32_t> capacity_; // slots per page
    std::vector<cl::Image2DArray> images_;
    std::vector<cl::Buffer> buffers_;
};

} // namespace noc

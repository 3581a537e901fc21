#pragma once
// Internal to the pack writer: a file written section by section without holding it in memory.
// Each section's bytes go straight to the file (optionally through a zlib stream) while its
// length and CRC-32 are counted, so a pack of any size is written with a few kilobytes beside the
// NocPack it comes from; the header and table, which describe the sections, are written last, at
// the start of the file.
#include "noc/runtime/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace noc {

// zlib's CRC-32 of `data` continued from `crc` (0 to start), fed in chunks zlib's lengths hold.
std::uint32_t crc32_continue(std::uint32_t crc, const void* data, std::size_t size);

class SectionSink {
  public:
    // Opens `file` (truncated) for writing; errors name `label`.
    SectionSink(const std::string& file, std::string label);
    ~SectionSink();
    SectionSink(const SectionSink&) = delete;
    SectionSink& operator=(const SectionSink&) = delete;

    // Pads with zeros to `offset` (at or after the current position) and starts a section there;
    // with `deflate`, what put() receives is compressed at zlib's default level.
    void begin(std::uint64_t offset, bool deflate);
    void put(const void* data, std::size_t size);
    struct Section {
        std::uint64_t offset = 0, length = 0; // length as stored (compressed when deflated)
        std::uint32_t crc = 0;                // of the stored bytes
    };
    Section end();

    std::uint64_t position() const { return position_; }
    // Writes `size` bytes at `offset` (inside what is written already), then closes the file.
    void finish_at(std::uint64_t offset, const void* data, std::size_t size);

  private:
    void raw(const void* data, std::size_t size); // to the file, counted in the section
    void drain(int flush);
    [[noreturn]] void fail(const std::string& why) const;
    int fd_ = -1;
    std::string label_;
    std::uint64_t position_ = 0;
    Section section_;
    std::uint32_t crc_ = 0;
    bool open_section_ = false, deflating_ = false;
    void* zstream_ = nullptr; // z_stream while deflating
};

} // namespace noc

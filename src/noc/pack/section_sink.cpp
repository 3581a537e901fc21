#include "noc/pack/section_sink.hpp"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>
#include <vector>

namespace noc {

namespace {
constexpr std::size_t kOutChunk = 1 << 16;
std::string errno_text() {
    return std::strerror(errno);
}
} // namespace

std::uint32_t crc32_continue(std::uint32_t crc, const void* data, std::size_t size) {
    const unsigned char* b = static_cast<const unsigned char*>(data);
    uLong c = crc;
    while (size > 0) { // zlib takes uInt lengths
        const uInt n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
        c = crc32(c, b, n);
        b += n;
        size -= n;
    }
    return static_cast<std::uint32_t>(c);
}

SectionSink::SectionSink(const std::string& file, std::string label) : label_(std::move(label)) {
    // O_NOFOLLOW: a temporary whose name was swapped for a symlink is never written through.
    fd_ = ::open(file.c_str(), O_WRONLY | O_TRUNC | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0) fail("cannot write: " + errno_text());
}

SectionSink::~SectionSink() {
    if (zstream_) {
        deflateEnd(static_cast<z_stream*>(zstream_));
        delete static_cast<z_stream*>(zstream_);
    }
    if (fd_ >= 0) ::close(fd_);
}

void SectionSink::fail(const std::string& why) const {
    throw Error(ErrorKind::Io, label_ + ": " + why);
}

void SectionSink::raw(const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    std::size_t left = size;
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            fail("write failed at byte " + std::to_string(position_) + ": " +
                 (n < 0 ? errno_text() : std::string("nothing written")));
        p += n;
        left -= static_cast<std::size_t>(n);
        position_ += static_cast<std::uint64_t>(n);
    }
    if (open_section_) {
        crc_ = crc32_continue(crc_, data, size);
        section_.length += size;
    }
}

void SectionSink::begin(std::uint64_t offset, bool deflate) {
    if (open_section_ || offset < position_) fail("sections out of order");
    static const char zeros[256] = {};
    while (position_ < offset)
        raw(zeros, static_cast<std::size_t>(std::min<std::uint64_t>(offset - position_, 256)));
    open_section_ = true;
    section_ = Section{};
    section_.offset = offset;
    crc_ = 0;
    deflating_ = deflate;
    if (deflate) {
        if (!zstream_) zstream_ = new z_stream();
        z_stream* z = static_cast<z_stream*>(zstream_);
        std::memset(z, 0, sizeof(*z));
        if (deflateInit(z, Z_DEFAULT_COMPRESSION) != Z_OK)
            fail("zlib could not start compressing the parameters");
    }
}

void SectionSink::drain(int flush) {
    z_stream* z = static_cast<z_stream*>(zstream_);
    unsigned char out[kOutChunk];
    int rc = Z_OK;
    do {
        z->next_out = out;
        z->avail_out = kOutChunk;
        rc = deflate(z, flush);
        if (rc == Z_STREAM_ERROR) fail("zlib could not compress the parameters");
        raw(out, kOutChunk - z->avail_out);
    } while (z->avail_out == 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
}

void SectionSink::put(const void* data, std::size_t size) {
    if (!open_section_) fail("bytes outside a section");
    if (!deflating_) return raw(data, size);
    z_stream* z = static_cast<z_stream*>(zstream_);
    const unsigned char* p = static_cast<const unsigned char*>(data);
    while (size > 0) {
        const uInt n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
        z->next_in = const_cast<unsigned char*>(p);
        z->avail_in = n;
        drain(Z_NO_FLUSH);
        p += n;
        size -= n;
    }
}

SectionSink::Section SectionSink::end() {
    if (!open_section_) fail("no section to end");
    if (deflating_) {
        z_stream* z = static_cast<z_stream*>(zstream_);
        z->next_in = nullptr;
        z->avail_in = 0;
        drain(Z_FINISH);
        deflateEnd(z);
        deflating_ = false;
    }
    open_section_ = false;
    section_.crc = crc_;
    return section_;
}

void SectionSink::finish_at(std::uint64_t offset, const void* data, std::size_t size) {
    if (open_section_ || offset + size > position_) fail("header outside the written file");
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::pwrite(fd_, p, size, static_cast<off_t>(offset));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail("write failed at byte " + std::to_string(offset) + ": " + errno_text());
        p += n;
        size -= static_cast<std::size_t>(n);
        offset += static_cast<std::uint64_t>(n);
    }
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("write failed: " + errno_text());
}

} // namespace noc

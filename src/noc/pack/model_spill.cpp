#include "noc/pack/model_spill.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/temporary_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace noc {

namespace {

std::string errno_text() {
    return std::strerror(errno);
}

// All `size` bytes at offset `at` through `io` (pread or pwrite), across short transfers and
// EINTR; a failure names the file, `what` failed and, for a transfer of nothing, `none`.
template <typename Io, typename Byte>
void transfer_all(Io io, int fd, Byte* p, std::size_t size, std::uint64_t at,
                  const std::string& path, const char* what, const char* none) {
    while (size > 0) {
        const ssize_t n = io(fd, p, size, static_cast<off_t>(at));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            throw Error(ErrorKind::InvalidArgument, path + ": " + what + " failed: " +
                                                        (n < 0 ? errno_text() : std::string(none)));
        p += n;
        at += static_cast<std::uint64_t>(n);
        size -= static_cast<std::size_t>(n);
    }
}

} // namespace

ModelSpill::ModelSpill(const std::string& output, const ModelConfig& config)
    : label_(output + "'s finished models") {
    const CacheBufferLayout one(config, 1);
    std::uint64_t before = 0;
    for (const CblComponent& c : one.components()) {
        strides_.push_back(c.stride);
        before_.push_back(before);
        before += c.stride;
    }
    fd_ = open_scratch_file_beside(output, "a scratch file for the finished models");
}

ModelSpill::~ModelSpill() {
    if (fd_ >= 0) ::close(fd_);
}

void ModelSpill::append(const CacheBufferLayout& layout, const std::vector<float>& params) {
    const std::vector<CblComponent>& comps = layout.components();
    if (comps.size() != strides_.size() || params.size() != layout.total_floats())
        throw Error(ErrorKind::InvalidArgument,
                    label_ + ": models of another configuration or size");
    const std::uint32_t n = layout.models();
    Group g{models_, n, end_};
    for (std::size_t c = 0; c < comps.size(); ++c) {
        if (comps[c].stride != strides_[c])
            throw Error(ErrorKind::InvalidArgument, label_ + ": models of another configuration");
        const std::size_t bytes = std::size_t(comps[c].stride) * n * sizeof(float);
        transfer_all(::pwrite, fd_, reinterpret_cast<const char*>(params.data() + comps[c].offset),
                     bytes, end_, label_, "writing finished models", "nothing written");
        end_ += bytes;
    }
    groups_.push_back(g);
    models_ += n;
}

void ModelSpill::read(std::size_t component, std::uint32_t first, std::uint32_t count,
                      float* dst) const {
    if (component >= strides_.size() || first > models_ || count > models_ - first)
        throw Error(ErrorKind::InvalidArgument,
                    label_ + ": models " + std::to_string(first) + ".." +
                        std::to_string(std::uint64_t(first) + count) + " of " +
                        std::to_string(models_) + " asked for");
    const std::uint64_t stride = strides_[component];
    // The groups holding [first, first + count), each read as one run.
    auto it = std::upper_bound(groups_.begin(), groups_.end(), first,
                               [](std::uint32_t m, const Group& g) { return m < g.first; });
    if (it != groups_.begin()) --it;
    for (std::uint32_t m = first, end = first + count; m < end; ++it) {
        const Group& g = *it;
        const std::uint32_t take = std::min(end, g.first + g.count) - m;
        const std::uint64_t offset =
            g.offset + (before_[component] * g.count + stride * (m - g.first)) * sizeof(float);
        transfer_all(::pread, fd_, reinterpret_cast<char*>(dst),
                     std::size_t(stride) * take * sizeof(float), offset, label_,
                     "reading finished models", "the file is short");
        dst += stride * take;
        m += take;
    }
}

} // namespace noc

#include "noc/pack/model_spill.hpp"

#include "noc/runtime/errors.hpp"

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

} // namespace

ModelSpill::ModelSpill(const std::string& path, const ModelConfig& config) : path_(path) {
    const CacheBufferLayout one(config, 1);
    std::uint64_t before = 0;
    for (const CblComponent& c : one.components()) {
        strides_.push_back(c.stride);
        before_.push_back(before);
        before += c.stride;
    }
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd_ < 0)
        throw Error(ErrorKind::InvalidArgument,
                    path + ": cannot create the bake's model file: " + errno_text());
}

ModelSpill::~ModelSpill() {
    if (fd_ >= 0) {
        ::close(fd_);
        ::unlink(path_.c_str());
    }
}

void ModelSpill::append(const CacheBufferLayout& layout, const std::vector<float>& params) {
    const std::vector<CblComponent>& comps = layout.components();
    if (comps.size() != strides_.size() || params.size() != layout.total_floats())
        throw Error(ErrorKind::InvalidArgument,
                    path_ + ": models of another configuration or size");
    const std::uint32_t n = layout.models();
    Group g{models_, n, end_};
    for (std::size_t c = 0; c < comps.size(); ++c) {
        if (comps[c].stride != strides_[c])
            throw Error(ErrorKind::InvalidArgument, path_ + ": models of another configuration");
        const char* p = reinterpret_cast<const char*>(params.data() + comps[c].offset);
        std::size_t left = std::size_t(comps[c].stride) * n * sizeof(float);
        std::uint64_t at = end_;
        while (left > 0) {
            const ssize_t w = ::pwrite(fd_, p, left, static_cast<off_t>(at));
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0)
                throw Error(ErrorKind::InvalidArgument,
                            path_ + ": writing finished models failed: " +
                                (w < 0 ? errno_text() : std::string("nothing written")));
            p += w;
            at += static_cast<std::uint64_t>(w);
            left -= static_cast<std::size_t>(w);
        }
        end_ = at;
    }
    groups_.push_back(g);
    models_ += n;
}

void ModelSpill::read(std::size_t component, std::uint32_t first, std::uint32_t count,
                      float* dst) const {
    if (component >= strides_.size() || first > models_ || count > models_ - first)
        throw Error(ErrorKind::InvalidArgument, path_ + ": models " + std::to_string(first) + ".." +
                                                    std::to_string(std::uint64_t(first) + count) +
                                                    " of " + std::to_string(models_) +
                                                    " asked for");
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
        char* p = reinterpret_cast<char*>(dst);
        std::size_t left = std::size_t(stride) * take * sizeof(float);
        std::uint64_t at = offset;
        while (left > 0) {
            const ssize_t r = ::pread(fd_, p, left, static_cast<off_t>(at));
            if (r < 0 && errno == EINTR) continue;
            if (r <= 0)
                throw Error(ErrorKind::InvalidArgument,
                            path_ + ": reading finished models failed: " +
                                (r < 0 ? errno_text() : std::string("the file is short")));
            p += r;
            at += static_cast<std::uint64_t>(r);
            left -= static_cast<std::size_t>(r);
        }
        dst += stride * take;
        m += take;
    }
}

} // namespace noc

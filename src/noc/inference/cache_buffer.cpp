#include "noc/inference/cache_buffer.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>

namespace noc {

CacheBuffer::CacheBuffer(Runtime& rt, const ModelConfig& config, std::uint32_t models,
                         const std::function<const std::vector<float>&(std::uint32_t)>& model,
                         std::uint64_t max_group_bytes)
    : config_(config), models_(models) {
    config.validate();
    std::uint64_t limit = rt.info().max_alloc;
    if (max_group_bytes > 0) limit = std::min(limit, max_group_bytes);
    limit = std::min<std::uint64_t>(limit, std::uint64_t{0xFFFFFFFFu} * 4); // 32-bit float offsets
    std::uint64_t per_model = CacheBufferLayout(config, 1).total_bytes();
    std::uint32_t per_group =
        static_cast<std::uint32_t>(std::max<std::uint64_t>(1, limit / per_model));
    for (std::uint32_t first = 0; first < models; first += per_group) {
        std::uint32_t n = std::min(per_group, models - first);
        CacheGroup g;
        g.layout = CacheBufferLayout(config, n);
        g.first_model = first;
        std::vector<float> host(g.layout.total_floats(), 0.0f);
        for (std::uint32_t i = 0; i < n; ++i)
            g.layout.scatter_model(i, model(first + i), host);
        std::string what = "a cache group of " + std::to_string(n) + " models";
        g.params = upload(rt, host, what);
        g.directory = upload(rt, g.layout.directory(), what);
        groups_.push_back(std::move(g));
    }
}

std::size_t CacheBuffer::group_of(std::uint32_t model) const {
    if (model >= models_)
        throw Error(ErrorKind::InvalidArgument, "cache buffer: model out of range");
    std::size_t g = 0;
    while (g + 1 < groups_.size() && groups_[g + 1].first_model <= model)
        ++g;
    return g;
}

std::uint64_t CacheBuffer::bytes() const {
    std::uint64_t b = 0;
    for (const CacheGroup& g : groups_)
        b += g.layout.total_bytes();
    return b;
}

} // namespace noc

#include "noc/model/cache_buffer_layout.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <limits>

namespace noc {

namespace {
constexpr std::uint32_t kAlignFloats = kCblAlignBytes / 4;
std::uint32_t align(std::uint32_t n) {
    return (n + kAlignFloats - 1) / kAlignFloats * kAlignFloats;
}
} // namespace

CacheBufferLayout::CacheBufferLayout(const ModelConfig& config, std::uint32_t models)
    : config_(config), models_(models) {
    config.validate();
    std::uint64_t offset = 0;
    auto add = [&](std::uint32_t size) {
        CblComponent c;
        c.offset = offset;
        c.size = size;
        c.stride = align(size);
        offset += static_cast<std::uint64_t>(c.stride) * models;
        components_.push_back(c);
    };
    for (int l = 0; l < config.levels; ++l)
        add(config.grid_params(l));
    for (int l = 0; l < config.layer_count(); ++l)
        add(config.layer_params(l));
    total_ = offset;
}

std::uint64_t CacheBufferLayout::grid_offset(std::uint32_t model, int level) const {
    const CblComponent& c = components_.at(static_cast<std::size_t>(level));
    return c.offset + static_cast<std::uint64_t>(model) * c.stride;
}

std::uint64_t CacheBufferLayout::weight_offset(std::uint32_t model, int layer) const {
    const CblComponent& c = components_.at(static_cast<std::size_t>(config_.levels + layer));
    return c.offset + static_cast<std::uint64_t>(model) * c.stride;
}

std::uint64_t CacheBufferLayout::bias_offset(std::uint32_t model, int layer) const {
    return weight_offset(model, layer) +
           static_cast<std::uint64_t>(config_.layer_in(layer)) * config_.layer_out(layer);
}

void CacheBufferLayout::scatter_model(std::uint32_t model, const std::vector<float>& packed,
                                      std::vector<float>& buffer) const {
    if (model >= models_ || packed.size() != config_.total_params() || buffer.size() != total_)
        throw Error(ErrorKind::InvalidArgument, "scatter_model: sizes do not match the layout");
    std::size_t src = 0;
    for (const CblComponent& c : components_) {
        std::copy_n(packed.begin() + static_cast<std::ptrdiff_t>(src), c.size,
                    buffer.begin() +
                        static_cast<std::ptrdiff_t>(c.offset + std::uint64_t(model) * c.stride));
        src += c.size;
    }
}

std::vector<float> CacheBufferLayout::gather_model(std::uint32_t model,
                                                   const std::vector<float>& buffer) const {
    if (model >= models_ || buffer.size() != total_)
        throw Error(ErrorKind::InvalidArgument, "gather_model: sizes do not match the layout");
    std::vector<float> packed;
    packed.reserve(config_.total_params());
    for (const CblComponent& c : components_) {
        auto first = buffer.begin() +
                     static_cast<std::ptrdiff_t>(c.offset + std::uint64_t(model) * c.stride);
        packed.insert(packed.end(), first, first + c.size);
    }
    return packed;
}

std::vector<float> CacheBufferLayout::transposed_weights(const std::vector<float>& buffer) const {
    if (buffer.size() != total_)
        throw Error(ErrorKind::InvalidArgument,
                    "transposed_weights: size does not match the layout");
    std::vector<float> out = buffer;
    for (std::uint32_t m = 0; m < models_; ++m)
        for (int l = 0; l < config_.layer_count(); ++l) {
            std::size_t w = weight_offset(m, l);
            std::size_t in = static_cast<std::size_t>(config_.layer_in(l));
            std::size_t n = static_cast<std::size_t>(config_.layer_out(l));
            for (std::size_t k = 0; k < in; ++k)
                for (std::size_t j = 0; j < n; ++j)
                    out[w + j * in + k] = buffer[w + k * n + j];
        }
    return out;
}

std::vector<std::uint32_t> CacheBufferLayout::directory() const {
    if (total_ > std::numeric_limits<std::uint32_t>::max())
        throw Error(ErrorKind::InvalidArgument, "cache buffer of " + std::to_string(total_) +
                                                    " floats is too large for one group: split it");
    std::vector<std::uint32_t> d;
    for (const CblComponent& c : components_) {
        d.push_back(static_cast<std::uint32_t>(c.offset));
        d.push_back(c.stride);
        d.push_back(c.size);
    }
    return d;
}

} // namespace noc

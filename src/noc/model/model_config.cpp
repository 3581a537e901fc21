#include "noc/model/model_config.hpp"

#include "noc/runtime/errors.hpp"

#include <cmath>
#include <sstream>

namespace noc {

int ModelConfig::resolution(int level) const {
    return static_cast<int>(std::floor(base_resolution * std::pow(per_level_scale, level) + 1e-9));
}

bool ModelConfig::dense(int level) const {
    std::uint64_t side = static_cast<std::uint64_t>(resolution(level)) + 1;
    return side * side <= (std::uint64_t{1} << log2_table_size);
}

std::uint32_t ModelConfig::entries(int level) const {
    std::uint32_t side = static_cast<std::uint32_t>(resolution(level)) + 1;
    return dense(level) ? side * side : (1u << log2_table_size);
}

int ModelConfig::layer_in(int layer) const {
    return layer == 0 ? inputs() : hidden;
}
int ModelConfig::layer_out(int layer) const {
    return layer == hidden_layers ? 1 : hidden;
}
std::uint32_t ModelConfig::layer_params(int layer) const {
    return static_cast<std::uint32_t>(layer_in(layer) * layer_out(layer) + layer_out(layer));
}

std::uint32_t ModelConfig::total_params() const {
    std::uint32_t n = 0;
    for (int l = 0; l < levels; ++l)
        n += grid_params(l);
    for (int l = 0; l < layer_count(); ++l)
        n += layer_params(l);
    return n;
}

void ModelConfig::validate() const {
    auto bad = [](const std::string& what) {
        throw Error(ErrorKind::InvalidArgument, "model configuration: " + what);
    };
    if (levels < 1 || levels > 16) bad("levels must be in 1..16");
    if (features < 1 || features > 8) bad("features per level must be in 1..8");
    if (inputs() > 64) bad("levels * features must be at most 64");
    if (base_resolution < 1 || base_resolution > 4096) bad("base resolution must be in 1..4096");
    if (!(per_level_scale >= 1.0 && per_level_scale <= 4.0)) bad("per-level scale must be in 1..4");
    // In double before any cast to int: a huge base * scale^levels would overflow it.
    if (base_resolution * std::pow(per_level_scale, levels - 1) > 65535.0)
        bad("finest level resolution exceeds 65535");
    if (log2_table_size < 4 || log2_table_size > 24) bad("log2 table size must be in 4..24");
    if (hidden < 16 || hidden > 256 || hidden % 16 != 0)
        bad("hidden width must be a multiple of 16 in 16..256");
    if (hidden_layers < 1 || hidden_layers > 8) bad("hidden layers must be in 1..8");
    // Each field is in range, so the count is at most 2^30 + a few hundred thousand.
    const std::uint64_t params = total_params();
    if (params > kMaxModelParams)
        bad(std::to_string(params) + " parameters a model, more than the " +
            std::to_string(kMaxModelParams) + " allowed (fewer levels, features or table entries)");
}

std::string ModelConfig::to_defines() const {
    validate();
    std::ostringstream o;
    o << "-DNOC_LEVELS=" << levels << " -DNOC_FEATURES=" << features << " -DNOC_INPUTS=" << inputs()
      << " -DNOC_HIDDEN=" << hidden << " -DNOC_HIDDEN_LAYERS=" << hidden_layers
      << " -DNOC_TABLE_SIZE=" << (1u << log2_table_size) << " -DNOC_RES_LIST=";
    for (int l = 0; l < levels; ++l)
        o << (l ? "," : "") << resolution(l);
    std::uint32_t layer_floats = 0;
    for (int l = 0; l < layer_count(); ++l)
        layer_floats += layer_params(l);
    o << " -DNOC_LAYER_FLOATS=" << layer_floats;
    o << " -DNOC_DENSE_LIST=";
    for (int l = 0; l < levels; ++l)
        o << (l ? "," : "") << (dense(l) ? 1 : 0);
    return o.str();
}

std::string ModelConfig::describe() const {
    std::ostringstream o;
    o << "grid " << levels << " levels x " << features << " features, resolutions";
    for (int l = 0; l < levels; ++l)
        o << " " << resolution(l) << (dense(l) ? "" : "(hashed)");
    o << ", table 2^" << log2_table_size << "; MLP " << inputs();
    for (int l = 0; l < hidden_layers; ++l)
        o << "->" << hidden;
    o << "->1 ReLU; " << total_params() << " parameters";
    return o.str();
}

bool ModelConfig::operator==(const ModelConfig& o) const {
    return levels == o.levels && features == o.features && base_resolution == o.base_resolution &&
           per_level_scale == o.per_level_scale && log2_table_size == o.log2_table_size &&
           hidden == o.hidden && hidden_layers == o.hidden_layers;
}

} // namespace noc

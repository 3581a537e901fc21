#include "noc/baseline/nerf_config.hpp"

#include "noc/runtime/errors.hpp"

#include <sstream>

namespace noc {

int NerfConfig::layer_in(int l) const {
    if (l == 0) return inputs();
    return l == skip ? hidden + inputs() : hidden;
}

int NerfConfig::layer_out(int l) const {
    return l == hidden_layers ? 1 : hidden;
}

std::uint32_t NerfConfig::layer_params(int l) const {
    return static_cast<std::uint32_t>(layer_in(l) * layer_out(l) + layer_out(l));
}

std::uint32_t NerfConfig::layer_offset(int l) const {
    std::uint32_t o = 0;
    for (int i = 0; i < l; ++i)
        o += layer_params(i);
    return o;
}

std::uint32_t NerfConfig::total_params() const {
    return layer_offset(layer_count());
}

void NerfConfig::validate() const {
    auto bad = [](const std::string& what) {
        throw Error(ErrorKind::InvalidArgument, "NeRF-MLP configuration: " + what);
    };
    if (frequencies < 0 || frequencies > 16) bad("frequencies must be in 0..16");
    if (hidden < 16 || hidden > 256 || hidden % 16 != 0)
        bad("hidden width must be a multiple of 16 in 16..256");
    if (hidden_layers < 1 || hidden_layers > 12) bad("hidden layers must be in 1..12");
    if (skip < 0 || skip >= hidden_layers)
        bad("the skip layer must be 0 (none) or a hidden layer after the first, below " +
            std::to_string(hidden_layers));
}

std::string NerfConfig::to_defines() const {
    validate();
    std::ostringstream o;
    o << "-DNERF_FREQUENCIES=" << frequencies << " -DNERF_INPUTS=" << inputs()
      << " -DNERF_HIDDEN=" << hidden << " -DNERF_HIDDEN_LAYERS=" << hidden_layers
      << " -DNERF_SKIP=" << skip << " -DNERF_PARAMS=" << total_params();
    return o.str();
}

std::string NerfConfig::describe() const {
    std::ostringstream o;
    o << "frequency encoding " << frequencies << " octaves (" << inputs() << " inputs); MLP";
    for (int l = 0; l < hidden_layers; ++l)
        o << "->" << hidden << (l == skip && skip > 0 ? "(skip)" : "");
    o << "->1 ReLU; " << total_params() << " parameters";
    return o.str();
}

bool NerfConfig::operator==(const NerfConfig& o) const {
    return frequencies == o.frequencies && hidden == o.hidden && hidden_layers == o.hidden_layers &&
           skip == o.skip;
}

} // namespace noc

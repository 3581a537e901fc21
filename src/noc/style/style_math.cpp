#include "noc/style/style_math.hpp"

#include "noc/runtime/kernel_contract.h"

#include <cmath>

namespace noc {

FillTransform fill_transform(const StyleNode& n) {
    const double th = double(n.rotation) * 3.14159265358979323846 / 180.0;
    const double c = std::cos(th), s = std::sin(th);
    FillTransform t;
    // Clockwise on screen with y down: the usual rotation matrix.
    t.m[0] = float(c * n.scale[0]);
    t.m[1] = float(-s * n.scale[1]);
    t.m[2] = n.offset[0];
    t.m[3] = float(s * n.scale[0]);
    t.m[4] = float(c * n.scale[1]);
    t.m[5] = n.offset[1];
    return t;
}

std::uint32_t style_hash(std::uint32_t x) {
    x ^= x >> 16;
    x *= NOC_HASH_MUL1;
    x ^= x >> 15;
    x *= NOC_HASH_MUL2;
    x ^= x >> 16;
    return x;
}

std::uint32_t style_lattice_hash(std::int32_t ix, std::int32_t iy, std::uint32_t seed) {
    return style_hash(static_cast<std::uint32_t>(ix) ^
                      style_hash(static_cast<std::uint32_t>(iy) ^ seed));
}

double max_outline_texels(double spread) {
    return spread - 1;
}
double max_glow_texels(double spread) {
    return spread - 0.5;
}
double max_softness_texels(double spread) {
    return spread - 1;
}
double max_offset_texels(double margin) {
    return margin;
}

} // namespace noc

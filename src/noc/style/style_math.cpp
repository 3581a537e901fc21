#include "noc/style/style_math.hpp"

#include "noc/model/train_reference.hpp"
#include "noc/runtime/kernel_contract.h"

#include <algorithm>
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

std::uint32_t style_lattice_hash(std::int32_t ix, std::int32_t iy, std::uint32_t seed) {
    return train_hash(static_cast<std::uint32_t>(ix) ^
                      train_hash(static_cast<std::uint32_t>(iy) ^ seed));
}

// The fixed effects' limits (the contract's insets), which style graphs share.
double max_outline_texels(double spread) {
    return spread - NOC_FX_OUTLINE_INSET;
}
double max_glow_texels(double spread) {
    return spread - NOC_FX_GLOW_INSET;
}
double max_softness_texels(double spread) {
    return spread - NOC_FX_SOFTNESS_INSET;
}
double max_bevel_texels(double spread) {
    return spread - 0.5;
}
double max_offset_texels(double margin) {
    return margin;
}
double min_glow_texels() {
    return 1e-3;
}
double min_bevel_texels() {
    return 0.5;
}

double max_checker_coord() {
    return 1e6;
}
double max_image_coord() {
    return 1e5;
}

BevelLight bevel_light(const StyleNode& n) {
    BevelLight b;
    const double l = std::sqrt(double(n.light[0]) * n.light[0] + double(n.light[1]) * n.light[1] +
                               double(n.light[2]) * n.light[2]);
    for (int k = 0; k < 3; ++k)
        b.L[k] = n.light[k] / l;
    const double H[3] = {b.L[0], b.L[1], b.L[2] + 1};
    const double h = std::sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
    for (int k = 0; k < 3; ++k)
        b.H[k] = h > 0 ? H[k] / h : 0;
    b.flat = std::max(b.L[2], 1e-3);
    return b;
}

} // namespace noc

#pragma once
// The texel grid every stage shares (docs/design.md, "Texel grid" and "Signed distance"): texel
// centres, the spread r, the normalised SDF, the three-state valid-region mask and bilinear
// sampling with the texel-centre convention. The numbers the kernels use come from
// runtime/kernel_contract.h.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/shape.hpp"
#include "noc/runtime/kernel_contract.h"

#include <cstdint>

namespace noc {

constexpr double kDefaultSpread = 4.0; // r, texels

enum class MaskState : std::uint8_t {
    Exterior = NOC_MASK_EXTERIOR,
    Band = NOC_MASK_BAND,
    Interior = NOC_MASK_INTERIOR
};
constexpr std::uint8_t mask_byte(MaskState m) {
    return static_cast<std::uint8_t>(m);
}

// The centre of the texel in column `col`, row `row` counted from the top, in texel units
// with y up: textures are stored top row first, as images are written.
inline Vec2 texel_centre(int col, int row, int size) {
    return {col + double(NOC_TEXEL_CENTRE), size - row - double(NOC_TEXEL_CENTRE)};
}

// sdf = clamp(0.5 + d / (2 r), 0, 1)
NOC_BASE_EXPORT double normalized_sdf(double d, double spread);
// Exterior for d <= -(r + 1), interior for d >= r + 1, band otherwise.
NOC_BASE_EXPORT MaskState mask_state(double d, double spread);

// Bilinear sampling in double precision (the C++ references' one sampler): texture
// size×size, top row first; (x, y) in texel units with texel i's value at x = i (so a point
// p of the unit square is at p * size - 0.5), clamp to edge.
NOC_BASE_EXPORT double bilinear_reference(const float* texture, int size, double x, double y);

} // namespace noc

#pragma once
// IEEE 754 binary16 ("half") conversion for packs stored at fp16 (pack/nocpack.hpp): bit exact,
// with no dependence on the host's F16C instructions.
#include "noc/export/noc_pack_export.h"

#include <cstdint>

namespace noc {

// The largest finite half, 65504.
constexpr float kHalfMax = 65504.0f;

// Rounds to the nearest half, ties to even; subnormals kept; beyond kHalfMax (after rounding)
// gives infinity, NaN stays NaN. Callers bound their values first.
NOC_PACK_EXPORT std::uint16_t float_to_half(float value);
// Exact: every half is a float.
NOC_PACK_EXPORT float half_to_float(std::uint16_t bits);

} // namespace noc

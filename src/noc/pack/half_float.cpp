#include "noc/pack/half_float.hpp"

#include <cstring>

namespace noc {

std::uint16_t float_to_half(float value) {
    std::uint32_t f;
    std::memcpy(&f, &value, 4);
    const std::uint32_t sign = (f >> 16) & 0x8000u;
    const std::uint32_t abs = f & 0x7FFFFFFFu;
    if (abs >= 0x7F800000u) // infinity or NaN (keeping NaN a quiet NaN)
        return static_cast<std::uint16_t>(sign | 0x7C00u | (abs > 0x7F800000u ? 0x0200u : 0u));
    // Below the smallest half subnormal's half-way point (2^-25): zero.
    if (abs < 0x33000001u) return static_cast<std::uint16_t>(sign);
    const int exponent = static_cast<int>(abs >> 23) - 127;
    std::uint32_t mantissa = (abs & 0x7FFFFFu) | 0x800000u; // with the implicit bit
    std::uint32_t half;
    if (exponent < -14) {
        // Subnormal half: shift the 24-bit mantissa so its units are 2^-24, rounding to even.
        const int shift = -exponent - 14 + 13;
        const std::uint32_t kept = mantissa >> shift;
        const std::uint32_t rest = mantissa & ((1u << shift) - 1u);
        const std::uint32_t halfway = 1u << (shift - 1);
        half = kept + ((rest > halfway || (rest == halfway && (kept & 1u))) ? 1u : 0u);
    } else {
        // Normal: 10 mantissa bits, round to nearest even; a carry moves into the exponent
        // (and past the largest exponent into infinity, 0x7C00).
        half = (static_cast<std::uint32_t>(exponent + 15) << 10) | ((mantissa >> 13) & 0x3FFu);
        const std::uint32_t rest = mantissa & 0x1FFFu;
        if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) half += 1;
        if (half >= 0x7C00u) half = 0x7C00u;
    }
    return static_cast<std::uint16_t>(sign | half);
}

float half_to_float(std::uint16_t bits) {
    const std::uint32_t sign = static_cast<std::uint32_t>(bits & 0x8000u) << 16;
    const std::uint32_t exponent = (bits >> 10) & 0x1Fu;
    std::uint32_t mantissa = bits & 0x3FFu;
    std::uint32_t f;
    if (exponent == 0x1F) {
        f = sign | 0x7F800000u | (mantissa << 13);
    } else if (exponent != 0) {
        f = sign | ((exponent + 127 - 15) << 23) | (mantissa << 13);
    } else if (mantissa == 0) {
        f = sign;
    } else {
        // Subnormal half: normalise.
        int e = -1;
        do {
            mantissa <<= 1;
            ++e;
        } while ((mantissa & 0x400u) == 0);
        f = sign | (static_cast<std::uint32_t>(127 - 15 - e) << 23) | ((mantissa & 0x3FFu) << 13);
    }
    float out;
    std::memcpy(&out, &f, 4);
    return out;
}

} // namespace noc

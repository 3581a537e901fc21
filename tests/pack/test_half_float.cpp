#include "noc/pack/half_float.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

using namespace noc;

namespace {

std::uint32_t bits_of(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

} // namespace

TEST_CASE("half floats: every half converts to a float and back unchanged", "[nocpack][half]") {
    for (std::uint32_t h = 0; h < 0x10000u; ++h) {
        const float f = half_to_float(static_cast<std::uint16_t>(h));
        const bool nan = (h & 0x7C00u) == 0x7C00u && (h & 0x3FFu) != 0;
        if (nan) {
            CHECK(std::isnan(f));
            CHECK(std::isnan(half_to_float(float_to_half(f))));
        } else if (float_to_half(f) != h) {
            FAIL_CHECK("half " << h << " -> " << f << " -> " << float_to_half(f));
        }
    }
}

TEST_CASE("half floats: known values and rounding", "[nocpack][half]") {
    CHECK(float_to_half(1.0f) == 0x3C00);
    CHECK(float_to_half(-2.0f) == 0xC000);
    CHECK(float_to_half(kHalfMax) == 0x7BFF);
    CHECK(float_to_half(65519.99f) == 0x7BFF); // below the half-way point to the next step
    CHECK(float_to_half(65520.0f) == 0x7C00);  // the tie rounds to even: infinity
    CHECK(float_to_half(std::ldexp(1.0f, -24)) == 0x0001); // the smallest subnormal
    CHECK(float_to_half(std::ldexp(1.0f, -25)) == 0x0000); // a tie with zero: even
    CHECK(float_to_half(std::ldexp(1.5f, -25)) == 0x0001);
    CHECK(float_to_half(std::ldexp(1.0f, -14)) == 0x0400); // the smallest normal
    CHECK(float_to_half(0.1f) == 0x2E66);
    CHECK(float_to_half(1.0f + 1.0f / 2048) == 0x3C00); // tie: even (down)
    CHECK(float_to_half(1.0f + 3.0f / 2048) == 0x3C02); // tie: even (up)
    CHECK(float_to_half(-0.0f) == 0x8000);
    CHECK(float_to_half(std::numeric_limits<float>::infinity()) == 0x7C00);
    CHECK(half_to_float(0x3555) == Approx(0.333251953125f).margin(0));
}

TEST_CASE("half floats: the conversion is the nearest half (against the compiler's _Float16)",
          "[nocpack][half]") {
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::uint32_t> any;
    int finite = 0, overflowed = 0; // both regimes must have been drawn
    for (int i = 0; i < 200000; ++i) {
        // Random bit patterns over the half range (and beyond it, into infinity).
        std::uint32_t u = any(rng);
        u = (u & 0x80000000u) | (0x30000000u + u % 0x18000000u);
        float f;
        std::memcpy(&f, &u, 4);
        const std::uint16_t h = float_to_half(f);
#ifdef __FLT16_MAX__
        const _Float16 ref = static_cast<_Float16>(f);
        std::uint16_t ref_bits;
        std::memcpy(&ref_bits, &ref, 2);
        if (h != ref_bits) FAIL_CHECK("float bits " << u << ": " << h << " vs " << ref_bits);
#endif
        // Nearest: no half is closer (ties to even).
        const float back = half_to_float(h);
        if (!std::isfinite(back)) ++overflowed;
        if (std::isfinite(back)) {
            ++finite;
            const float err = std::fabs(back - f);
            for (int step : {-1, 1}) {
                const std::uint16_t n = static_cast<std::uint16_t>(h + step);
                const float other = half_to_float(n);
                if (std::isfinite(other) && (n & 0x7FFFu) != 0x7FFFu && ((n ^ h) & 0x8000u) == 0 &&
                    std::fabs(other - f) < err)
                    FAIL_CHECK("float bits " << bits_of(f) << ": half " << n << " is closer");
            }
        }
    }
    CHECK(finite > 100000);
    CHECK(overflowed > 1000);
}

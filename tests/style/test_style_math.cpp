// style_math against values worked out by hand here (not through style_math or the twin): the
// fill transform's matrix, the noises' lattice hash, the bands' reach in texels and the bevel's
// light. Both the generated OpenCL C and its C++ twin take these numbers, so a twin comparison
// cannot see a wrong one (tests/style/test_style_examples.cpp checks the kernel's own).
#include "noc/style/style_math.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

using namespace noc;

namespace {

StyleNode transformed(float sx, float sy, float rotation, float ox, float oy) {
    StyleNode n;
    n.kind = NodeKind::LinearGradient;
    n.scale[0] = sx, n.scale[1] = sy;
    n.rotation = rotation;
    n.offset[0] = ox, n.offset[1] = oy;
    return n;
}

// Chris Wellons' "lowbias32" integer hash, written out from its published constants (the kernel
// contract's NOC_HASH_MUL1/2): xorshift 16, multiply, xorshift 15, multiply, xorshift 16.
std::uint32_t lowbias32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

} // namespace

TEST_CASE("style math: the fill transform is scale, then clockwise rotation, then offset",
          "[style][style-math][portable]") {
    // No transform: the identity.
    const FillTransform id = fill_transform(StyleNode{});
    const float identity[6] = {1, 0, 0, 0, 1, 0};
    for (int k = 0; k < 6; ++k)
        CHECK(id.m[k] == identity[k]);
    // 90 degrees: with y down, clockwise takes +x to +y. p = (1, 0) scaled by (2, 3) is (2, 0),
    // turned to (0, 2), moved by (0.25, -0.5): q = (0.25, 1.5). p = (0, 1) -> (0, 3) -> (-3, 0).
    {
        const FillTransform t = fill_transform(transformed(2, 3, 90, 0.25f, -0.5f));
        const double want[6] = {0, -3, 0.25, 2, 0, -0.5};
        for (int k = 0; k < 6; ++k)
            CHECK(t.m[k] == Approx(want[k]).margin(1e-6)); // cos 90 deg is 6e-17 in doubles
        CHECK(t.m[0] * 1 + t.m[1] * 0 + t.m[2] == Approx(0.25).margin(1e-6));
        CHECK(t.m[3] * 1 + t.m[4] * 0 + t.m[5] == Approx(1.5).margin(1e-6));
    }
    // 30 degrees: cos = sqrt(3)/2, sin = 1/2; columns scaled by sx = 2 and sy = 3.
    {
        const FillTransform t = fill_transform(transformed(2, 3, 30, 0, 0));
        const double c = std::sqrt(3.0) / 2, s = 0.5;
        const double want[6] = {2 * c, -3 * s, 0, 2 * s, 3 * c, 0};
        for (int k = 0; k < 6; ++k)
            CHECK(t.m[k] == Approx(want[k]).epsilon(1e-6)); // float storage: 6e-8 relative
    }
    // -90 degrees (the metal example's gradient): q.x = v, so t runs top to bottom.
    {
        const FillTransform t = fill_transform(transformed(1, 1, -90, 0, 0));
        CHECK(t.m[0] == Approx(0).margin(1e-6));
        CHECK(t.m[1] == Approx(1).margin(1e-6));
        CHECK(t.m[3] == Approx(-1).margin(1e-6));
        CHECK(t.m[4] == Approx(0).margin(1e-6));
    }
}

TEST_CASE("style math: the lattice hash is lowbias32 of x xor lowbias32 of y xor the seed",
          "[style][style-math][portable]") {
    // lowbias32(0) = 0, so the origin under seed 0 hashes to 0.
    CHECK(style_lattice_hash(0, 0, 0) == 0u);
    // Values from an independent Python implementation of the same three lines.
    CHECK(style_lattice_hash(1, 0, 0) == 0x688990c0u);
    CHECK(style_lattice_hash(3, -2, 7) == 0xeba30082u);
    CHECK(style_lattice_hash(-1, 2, 7) == 0x5cbd5779u);
    CHECK(style_lattice_hash(123456, -654321, 4294967295u) == 0xe6942577u);
    // And the formula over a spread of points, negative ones as their two's complement.
    for (std::int32_t x : {-70000, -3, 0, 5, 1 << 20})
        for (std::int32_t y : {-9, 0, 2, 77777})
            for (std::uint32_t seed : {0u, 7u, 0xdeadbeefu}) {
                INFO(x << ", " << y << ", seed " << seed);
                CHECK(style_lattice_hash(x, y, seed) ==
                      lowbias32(std::uint32_t(x) ^ lowbias32(std::uint32_t(y) ^ seed)));
            }
}

TEST_CASE("style math: bands reach what the SDF's spread holds", "[style][style-math][portable]") {
    // The SDF stores d / (2r) + 1/2, clamped: it saturates r texels from the edge. An outline's
    // edge ramp (one pixel wide about d = -w) and a shadow's softness ramp must end a texel
    // inside that, r - 1; a glow's falloff (1 + d/w)^2 reaches 0 at d = -w, which may go to
    // r - 1/2; a shadow's offset is what the texture's empty margin holds.
    CHECK(max_outline_texels(4) == 3);
    CHECK(max_outline_texels(8) == 7);
    CHECK(max_glow_texels(4) == 3.5);
    CHECK(max_glow_texels(16) == 15.5);
    CHECK(max_softness_texels(4) == 3);
    CHECK(max_softness_texels(8) == 7);
    CHECK(max_offset_texels(4) == 4);
    CHECK(max_offset_texels(8.5) == 8.5);
    // A bevel's depth: half a texel at least, and the glow's radius, as far as the SDF holds.
    CHECK(min_bevel_texels() == 0.5);
    CHECK(max_bevel_texels(4) == 3.5);
    CHECK(max_bevel_texels(8) == 7.5);
    CHECK(min_glow_texels() == 1e-3);
}

TEST_CASE("style math: each limit of the spread is the spread less a fixed inset",
          "[style][style-math][portable]") {
    // The generated code takes the spread at run time and writes each limit as spread - inset,
    // the inset read off the function (style_codegen.cpp: spread_limit): that is the twin's
    // limit only while the function keeps this form, at every spread a pack may have (1 to 24).
    struct Limit {
        const char* name;
        double (*f)(double);
    };
    for (const Limit& l :
         {Limit{"outline", max_outline_texels}, Limit{"glow", max_glow_texels},
          Limit{"softness", max_softness_texels}, Limit{"bevel", max_bevel_texels}}) {
        INFO(l.name);
        const double inset = -l.f(0); // as spread_limit reads it
        for (double r : {1.0, 2.5, 4.0, 8.0, 16.0, 24.0})
            CHECK(r - l.f(r) == inset);
    }
}

TEST_CASE("style math: the bevel's light and half vector", "[style][style-math][portable]") {
    StyleNode n;
    n.kind = NodeKind::Bevel;
    // The default light (-1, -1, 1): L = (-1, -1, 1) / sqrt(3); H = (L + (0, 0, 1)) normalised.
    {
        const BevelLight b = bevel_light(n);
        const double l = 1 / std::sqrt(3.0);
        const double hz = l + 1, h = std::sqrt(l * l + l * l + hz * hz);
        CHECK(b.L[0] == Approx(-l));
        CHECK(b.L[1] == Approx(-l));
        CHECK(b.L[2] == Approx(l));
        CHECK(b.H[0] == Approx(-l / h));
        CHECK(b.H[1] == Approx(-l / h));
        CHECK(b.H[2] == Approx(hz / h));
        CHECK(b.flat == Approx(l)); // a flat face's diffuse term L.z
    }
    // The metal example's light (-1, -1.5, 1.2): |light| = sqrt(4.69).
    {
        n.light[0] = -1, n.light[1] = -1.5f, n.light[2] = 1.2f;
        const BevelLight b = bevel_light(n);
        const double l = std::sqrt(4.69);
        CHECK(b.L[0] == Approx(-1 / l));
        CHECK(b.L[1] == Approx(-1.5 / l));
        CHECK(b.L[2] == Approx(1.2 / l));
        CHECK(b.flat == Approx(1.2 / l));
        const double hx = -1 / l, hy = -1.5 / l, hz = 1.2 / l + 1;
        const double h = std::sqrt(hx * hx + hy * hy + hz * hz);
        CHECK(b.H[2] == Approx(hz / h));
        CHECK(b.H[2] == Approx(0.8815).epsilon(1e-4)); // worked by hand: 1.55411 / 1.76302
    }
    // Light along x: H halfway between x and z, and the flat divisor floored at 1e-3.
    {
        n.light[0] = 3, n.light[1] = 0, n.light[2] = 0;
        const BevelLight b = bevel_light(n);
        CHECK(b.L[0] == Approx(1));
        CHECK(b.H[0] == Approx(1 / std::sqrt(2.0)));
        CHECK(b.H[2] == Approx(1 / std::sqrt(2.0)));
        CHECK(b.flat == 1e-3);
    }
    // Light from behind, straight: L + z is zero, so H is zero (no highlight), not NaN.
    {
        n.light[0] = 0, n.light[1] = 0, n.light[2] = -2;
        const BevelLight b = bevel_light(n);
        CHECK(b.L[2] == Approx(-1));
        for (double h : b.H)
            CHECK(h == 0);
        CHECK(b.flat == 1e-3);
    }
}

#pragma once
// What the generated OpenCL C (style_codegen.hpp) and the C++ twin (style_reference.hpp) compute
// from the same numbers: a fill source's point transform, the lattice hash of the noises, the
// lengths a node turns into texels and how far the SDF lets them go. Both sides take these from
// here (the generator calls these functions and writes what they return into the code), so a
// graph means one thing on the device and in the reference.
#include "noc/export/noc_base_export.h"
#include "noc/style/style_graph.hpp"

#include <cstdint>

namespace noc {

// q = (m[0] x + m[1] y + m[2], m[3] x + m[4] y + m[5]) for the node's point (x, y): its scale,
// then its clockwise rotation, then its offset.
struct NOC_BASE_EXPORT FillTransform {
    float m[6] = {1, 0, 0, 0, 1, 0};
};
NOC_BASE_EXPORT FillTransform fill_transform(const StyleNode& node);

// The noises' hash of lattice point (ix, iy) under `seed`: the training's integer hash
// (model/train_reference.hpp: two multiply-xorshift rounds with the contract's constants), twice.
NOC_BASE_EXPORT std::uint32_t style_lattice_hash(std::int32_t ix, std::int32_t iy,
                                                 std::uint32_t seed);

// How far each kind of length may reach in texels for an SDF of spread r (and for offsets, the
// glyph fit's margin): a band saturates where the SDF does. The twin calls these; the generated
// code calls them too, when it is written: the margin is known then, so the offset limit is a
// literal; the spread is the frame's (the shading functions' `spread` argument), so each limit
// of r must stay r less a fixed inset, which the generator reads off the function and writes as
// `spread - inset` (style_codegen.cpp: spread_limit; tests/style/test_style_math.cpp holds
// them to that form). The outline's, glow's and softness's insets are the kernel contract's
// NOC_FX_*_INSET, which the fixed effects read too.
NOC_BASE_EXPORT double max_outline_texels(double spread);  // r - 1
NOC_BASE_EXPORT double max_glow_texels(double spread);     // r - 1/2
NOC_BASE_EXPORT double max_softness_texels(double spread); // r - 1
NOC_BASE_EXPORT double max_bevel_texels(double spread);    // r - 1/2
NOC_BASE_EXPORT double max_offset_texels(double margin);   // the margin
// The floors, literals in the generated code: a glow's radius (its falloff divides by it) and a
// bevel's depth (its height's slope does).
NOC_BASE_EXPORT double min_glow_texels();  // 1e-3
NOC_BASE_EXPORT double min_bevel_texels(); // 1/2

// How far a fill point may lie, each coordinate, before a checker floors it into cells or an
// image scales it to texels and floors it: clamped to within this of 0, so the conversion to an
// integer stays in range (literals in the generated code).
NOC_BASE_EXPORT double max_checker_coord(); // 1e6
NOC_BASE_EXPORT double max_image_coord();   // 1e5 (times a side of at most kMaxStyleImageSide)

// A bevel's light: its direction L and the half vector H (both unit), and L's z, by which a flat
// face's diffuse term is divided so that it keeps its colour (at least 1e-3).
struct NOC_BASE_EXPORT BevelLight {
    double L[3] = {0, 0, 1}, H[3] = {0, 0, 1};
    double flat = 1;
};
NOC_BASE_EXPORT BevelLight bevel_light(const StyleNode& node);

} // namespace noc

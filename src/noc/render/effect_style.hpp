#pragma once
// Procedural effects drawn from each instance's SDF (docs/design.md, "Procedural effects"), one
// style for a whole scene (a text run, a label layer). Per instance, back to front: drop
// shadow, glow, outline, then the fill in the instance's colour, composited "over" each other
// and then over what lies behind. Sizes are output pixels, so effects look alike on glyphs
// whose textures have different scales (the glyph fit); each instance turns them into its own
// texels and clamps them to what its SDF holds (the SDF's spread r, and for shadows the
// contract's NOC_FX_MAX_SHADOW_OFFSET, the default 4-texel margin).
#include "noc/export/noc_base_export.h"
#include "noc/runtime/kernel_contract.h"
#include "noc/sdf/texel_grid.hpp"

namespace noc {

struct NOC_BASE_EXPORT EffectStyle {
    float outline_width = 0;               // pixels outside the outline; 0 = none
    float outline_color[4] = {0, 0, 0, 1}; // straight RGBA
    float glow_radius = 0;                 // pixels; opacity (1 - distance / radius)^2 outside
    float glow_color[4] = {1, 1, 1, 1};
    float shadow_offset[2] = {0, 0};      // pixels, right and down in the instance's frame
    float shadow_softness = 0;            // pixels of the shadow's edge ramp (at least one)
    float shadow_color[4] = {0, 0, 0, 0}; // alpha 0 = no shadow
    bool any() const { return outline_width > 0 || glow_radius > 0 || shadow_color[3] > 0; }
    // Throws InvalidArgument for negative, non-finite or absurd (> 1024 px) sizes or colours
    // outside [0, 1].
    void validate() const;
    // The struct the shading kernel reads.
    NocEffectParams to_params() const;
};

// An instance's effect sizes in its texels, clamped to what its SDF of spread r holds (outline
// r - 1, glow r - 1/2, shadow ramp r - 1; the offsets to the contract's 4-texel margin), for an
// instance drawn at k output pixels per texel (the same arithmetic as noc_fx_texels in the
// rasterizer).
struct NOC_BASE_EXPORT EffectTexels {
    double outline = 0, glow = 0, shadow_dx = 0, shadow_dy = 0, shadow_ramp = 0;
};
NOC_BASE_EXPORT EffectTexels effect_texels(const EffectStyle& style, double k,
                                           double spread = kDefaultSpread);

} // namespace noc

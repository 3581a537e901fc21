#include "noc/render/effect_style.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace noc {

void EffectStyle::validate() const {
    auto bad = [](const std::string& w) {
        throw Error(ErrorKind::InvalidArgument, "effects: " + w);
    };
    auto size_ok = [](float x) { return x >= 0 && x <= 1024; };
    if (!size_ok(outline_width)) bad("outline width must be in [0, 1024] pixels");
    if (!size_ok(glow_radius)) bad("glow radius must be in [0, 1024] pixels");
    if (!size_ok(shadow_softness)) bad("shadow softness must be in [0, 1024] pixels");
    if (!(std::fabs(shadow_offset[0]) <= 1024 && std::fabs(shadow_offset[1]) <= 1024))
        bad("shadow offset must be within 1024 pixels");
    for (const float* c : {outline_color, glow_color, shadow_color})
        for (int i = 0; i < 4; ++i)
            if (!(c[i] >= 0 && c[i] <= 1)) bad("colours must be in [0, 1]");
}

NocEffectParams EffectStyle::to_params() const {
    NocEffectParams p{};
    std::copy(shadow_color, shadow_color + 4, p.shadow_color);
    std::copy(glow_color, glow_color + 4, p.glow_color);
    std::copy(outline_color, outline_color + 4, p.outline_color);
    p.outline_width = outline_width;
    p.glow_radius = glow_radius;
    p.shadow_offset[0] = shadow_offset[0];
    p.shadow_offset[1] = shadow_offset[1];
    p.shadow_softness = shadow_softness;
    return p;
}

EffectTexels effect_texels(const EffectStyle& fx, double k, double spread) {
    EffectTexels t;
    // In float, as the kernel's clamps: r less the contract's insets.
    t.outline = std::min(fx.outline_width / k, double(float(spread) - NOC_FX_OUTLINE_INSET));
    t.glow = std::min(fx.glow_radius / k, double(float(spread) - NOC_FX_GLOW_INSET));
    const double s = NOC_FX_MAX_SHADOW_OFFSET;
    t.shadow_dx = std::clamp(fx.shadow_offset[0] / k, -s, s);
    t.shadow_dy = std::clamp(fx.shadow_offset[1] / k, -s, s);
    t.shadow_ramp = std::max(
        std::min(fx.shadow_softness / k, double(float(spread) - NOC_FX_SOFTNESS_INSET)), 1 / k);
    return t;
}

} // namespace noc

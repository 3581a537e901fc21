#include "noc/scene.hpp"

#include "noc/errors.hpp"
#include "noc/model_init.hpp"

#include <cmath>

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

Scene generate_scene(const SceneSettings& s, std::uint32_t textures) {
    if (textures == 0) throw Error(ErrorKind::InvalidArgument, "scene: no textures to place");
    if (!(s.min_size > 0) || !(s.max_size >= s.min_size) || s.width < 1 || s.height < 1 ||
        s.width > 16384 || s.height > 16384)
        throw Error(ErrorKind::InvalidArgument, "scene: sizes out of range");
    Scene sc;
    sc.width = s.width;
    sc.height = s.height;
    SplitMix64 r(s.seed);
    sc.instances.resize(s.instances);
    double lmin = std::log(s.min_size), lmax = std::log(s.max_size);
    for (GlyphInstance& g : sc.instances) {
        g.texture = static_cast<std::uint32_t>(r.uniform() * textures) % textures;
        g.x = static_cast<float>(r.uniform() * s.width);
        g.y = static_cast<float>(r.uniform() * s.height);
        g.size = static_cast<float>(std::exp(lmin + (lmax - lmin) * r.uniform()));
        g.rotation = s.rotate ? static_cast<float>((r.uniform() - 0.5) * 2 * M_PI) : 0.0f;
        g.depth = static_cast<float>(r.uniform());
        for (int k = 0; k < 3; ++k)
            g.color[k] = static_cast<float>(0.2 + 0.8 * r.uniform());
        g.color[3] = 1.0f;
    }
    return sc;
}

} // namespace noc

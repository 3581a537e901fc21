#include "noc/render/scene.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/random.hpp"

#include <cmath>

namespace noc {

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

#include "noc/baseline/scene_opacity_reference.hpp"

#include "noc/render/scene_reference.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

std::vector<std::uint32_t> render_scene_opacity_reference(const Scene& sc, int size,
                                                          const InstanceOpacity& opacity) {
    const std::vector<std::uint32_t> order = scene_draw_order(sc);
    std::vector<std::uint32_t> out(std::size_t(sc.width) * sc.height, 0u);
    for (int y = 0; y < sc.height; ++y)
        for (int x = 0; x < sc.width; ++x) {
            const double a0 = sc.background[3];
            double c[4] = {sc.background[0] * a0, sc.background[1] * a0, sc.background[2] * a0, a0};
            for (std::uint32_t i : order) {
                const GlyphInstance& g = sc.instances[i];
                // The rasterizer's instance frame (scene_reference.cpp): rotate into it.
                double dx = x + 0.5 - g.x, dy = y + 0.5 - g.y;
                double cs = std::cos(g.rotation), sn = std::sin(g.rotation);
                double u = (cs * dx + sn * dy) / g.size + 0.5,
                       v = (-sn * dx + cs * dy) / g.size + 0.5;
                if (u < 0 || u >= 1 || v < 0 || v >= 1) continue;
                double a = g.color[3] * opacity(g.texture, u, v, double(g.size) / size);
                for (int ch = 0; ch < 3; ++ch)
                    c[ch] = g.color[ch] * a + (1 - a) * c[ch];
                c[3] = a + (1 - a) * c[3];
            }
            std::uint32_t& p = out[std::size_t(y) * sc.width + x];
            for (int ch = 0; ch < 4; ++ch)
                p |= static_cast<std::uint32_t>(std::lround(std::clamp(c[ch], 0.0, 1.0) * 255))
                     << (8 * ch);
        }
    return out;
}

} // namespace noc

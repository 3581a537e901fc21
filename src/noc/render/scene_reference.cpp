#include "noc/render/scene_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace noc {

std::vector<std::uint32_t> render_scene_reference(const Scene& sc,
                                                  const std::vector<std::vector<float>>& textures,
                                                  int size, float threshold, float spread) {
    std::vector<std::uint32_t> order(sc.instances.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        float da = sc.instances[a].depth, db = sc.instances[b].depth;
        return da > db || (da == db && a < b);
    });
    auto sample = [&](const std::vector<float>& tex, double u, double v) {
        return bilinear_reference(tex.data(), size, u * size - 0.5, v * size - 0.5);
    };
    const EffectStyle& fx = sc.effects;
    fx.validate();
    std::vector<std::uint32_t> out(std::size_t(sc.width) * sc.height);
    for (int y = 0; y < sc.height; ++y)
        for (int x = 0; x < sc.width; ++x) {
            double a0 = sc.background[3];
            double c[4] = {sc.background[0] * a0, sc.background[1] * a0, sc.background[2] * a0, a0};
            for (std::uint32_t i : order) {
                const GlyphInstance& g = sc.instances[i];
                double dx = x + 0.5 - g.x, dy = y + 0.5 - g.y;
                double cs = std::cos(g.rotation), sn = std::sin(g.rotation);
                double u = (cs * dx + sn * dy) / g.size + 0.5,
                       v = (-sn * dx + cs * dy) / g.size + 0.5;
                if (u < 0 || u >= 1 || v < 0 || v >= 1) continue;
                const std::vector<float>& tex = textures.at(g.texture);
                double sdf = sample(tex, u, v);
                double k = double(g.size) / size;
                double o = std::clamp((sdf - threshold) * 2 * spread * k + 0.5, 0.0, 1.0);
                // The instance's layers back to front, then the result over the frame (with no
                // effects the fill alone: the same arithmetic as one "over").
                double acc[4] = {0, 0, 0, 0};
                auto over = [&](const float* col, double op) {
                    double a = col[3] * op;
                    for (int ch = 0; ch < 3; ++ch)
                        acc[ch] = col[ch] * a + (1 - a) * acc[ch];
                    acc[3] = a + (1 - a) * acc[3];
                };
                double d = (sdf - threshold) * 2 * spread; // texels, positive inside
                // Effect sizes are output pixels: this instance's texels, clamped to the SDF.
                EffectTexels ft = effect_texels(fx, k);
                double w = ft.outline, rg = ft.glow, sx = ft.shadow_dx, sy = ft.shadow_dy,
                       ramp = ft.shadow_ramp;
                if (fx.shadow_color[3] > 0) {
                    double ds =
                        (sample(tex, u - sx / size, v - sy / size) - threshold) * 2 * spread;
                    over(fx.shadow_color, std::clamp(ds / ramp + 0.5, 0.0, 1.0));
                }
                if (rg > 0) {
                    double gl = std::clamp(1 + d / rg, 0.0, 1.0);
                    over(fx.glow_color, gl * gl);
                }
                if (w > 0) over(fx.outline_color, std::clamp((d + w) * k + 0.5, 0.0, 1.0));
                over(g.color, o);
                for (int ch = 0; ch < 4; ++ch)
                    c[ch] = acc[ch] + (1 - acc[3]) * c[ch];
            }
            std::uint32_t px = 0;
            for (int ch = 0; ch < 4; ++ch)
                px |= static_cast<std::uint32_t>(std::lround(std::clamp(c[ch], 0.0, 1.0) * 255))
                      << (8 * ch);
            out[std::size_t(y) * sc.width + x] = px;
        }
    return out;
}

} // namespace noc

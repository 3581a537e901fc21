#include "noc/render/scene_reference.hpp"

#include "noc/render/render_reference.hpp"
#include "noc/style/style_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace noc {

namespace {
// clamp(x, 0, 1) and its derivative (0 where it saturates, as the kernels' backward passes).
double clamp01(double x, double* d, double slope) {
    *d = x > 0 && x < 1 ? slope : 0;
    return std::clamp(x, 0.0, 1.0);
}
} // namespace

std::vector<std::uint32_t> scene_draw_order(const Scene& sc) {
    std::vector<std::uint32_t> order(sc.instances.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        float da = sc.instances[a].depth, db = sc.instances[b].depth;
        return da > db || (da == db && a < b);
    });
    return order;
}

namespace {
// Pixel centre (px, py) in the instance's texture square: false outside it.
bool instance_point(const GlyphInstance& g, double px, double py, double& u, double& v) {
    const double dx = px - g.x, dy = py - g.y;
    const double cs = std::cos(g.rotation), sn = std::sin(g.rotation);
    u = (cs * dx + sn * dy) / g.size + 0.5, v = (-sn * dx + cs * dy) / g.size + 0.5;
    return u >= 0 && u < 1 && v >= 0 && v < 1;
}
} // namespace

bool instance_layers_reference(const GlyphInstance& g, const EffectStyle& fx,
                               const std::vector<float>& tex, int size, float threshold,
                               float spread, double px, double py, InstanceLayers& out) {
    double u, v;
    if (!instance_point(g, px, py, u, v)) return false;
    auto sample = [&](double su, double sv) {
        return bilinear_reference(tex.data(), size, su * size - 0.5, sv * size - 0.5);
    };
    out = InstanceLayers{};
    out.u = u, out.v = v;
    const double sdf = sample(u, v);
    const double k = double(g.size) / size;          // on-screen pixels per texel
    const double d = (sdf - threshold) * 2 * spread; // texels, positive inside
    // Effect sizes are output pixels: this instance's texels, clamped to the SDF.
    const EffectTexels ft = effect_texels(fx, k, spread);
    auto add = [&](const float* color, double opacity, double d_main, double d_shadow) {
        int i = out.count++;
        out.color[i] = color;
        out.opacity[i] = opacity;
        out.d_main[i] = d_main;
        out.d_shadow[i] = d_shadow;
    };
    double dd;
    if (fx.shadow_color[3] > 0) {
        out.shadow_u = u - ft.shadow_dx / size, out.shadow_v = v - ft.shadow_dy / size;
        double ds = (sample(out.shadow_u, out.shadow_v) - threshold) * 2 * spread;
        double o = clamp01(ds / ft.shadow_ramp + 0.5, &dd, 2 * spread / ft.shadow_ramp);
        add(fx.shadow_color, o, 0, dd);
    }
    if (ft.glow > 0) {
        double gl = clamp01(1 + d / ft.glow, &dd, 2 * spread / ft.glow);
        add(fx.glow_color, gl * gl, 2 * gl * dd, 0);
    }
    if (ft.outline > 0) {
        double o = clamp01((d + ft.outline) * k + 0.5, &dd, 2 * spread * k);
        add(fx.outline_color, o, dd, 0);
    }
    const double kf = fill_pixels_per_texel(k, spread);
    double o = clamp01((sdf - threshold) * 2 * spread * kf + 0.5, &dd, 2 * spread * kf);
    add(g.color, o, dd, 0);
    return true;
}

bool styled_instance_reference(const GlyphInstance& g, const StyleGraph& style,
                               const std::vector<float>& tex, int size, float threshold,
                               float spread, double margin, double px, double py, double acc[4]) {
    double u, v;
    if (!instance_point(g, px, py, u, v)) return false;
    StylePixel p;
    p.u = u, p.v = v, p.px = px, p.py = py;
    p.kpx = double(g.size) / size;
    p.em_texels = g.em_texels;
    p.color = g.color;
    p.size = size;
    p.threshold = threshold, p.spread = spread;
    p.margin = margin;
    p.sdf = [&](double su, double sv) {
        return bilinear_reference(tex.data(), size, su * size - 0.5, sv * size - 0.5);
    };
    const double kf = fill_pixels_per_texel(p.kpx, spread);
    p.fill_opacity = std::clamp((p.sdf(u, v) - threshold) * 2 * spread * kf + 0.5, 0.0, 1.0);
    style_reference(style, p, acc);
    return true;
}

void composite_layers(const InstanceLayers& l, double acc[4]) {
    std::fill(acc, acc + 4, 0.0);
    for (int i = 0; i < l.count; ++i) {
        double a = l.color[i][3] * l.opacity[i];
        for (int ch = 0; ch < 3; ++ch)
            acc[ch] = l.color[i][ch] * a + (1 - a) * acc[ch];
        acc[3] = a + (1 - a) * acc[3];
    }
}

std::vector<double>
render_scene_composite_reference(const Scene& sc, const std::vector<std::vector<float>>& textures,
                                 int size, float threshold, float spread) {
    const std::vector<std::uint32_t> order = scene_draw_order(sc);
    sc.effects.validate();
    std::vector<double> out(std::size_t(sc.width) * sc.height * 4);
    for (int y = 0; y < sc.height; ++y)
        for (int x = 0; x < sc.width; ++x) {
            double* c = &out[(std::size_t(y) * sc.width + x) * 4];
            const double a0 = sc.background[3];
            for (int ch = 0; ch < 3; ++ch)
                c[ch] = sc.background[ch] * a0;
            c[3] = a0;
            for (std::uint32_t i : order) {
                const GlyphInstance& g = sc.instances[i];
                double acc[4];
                if (!sc.styles.empty()) {
                    const StyleGraph& style =
                        sc.styles[std::min<std::size_t>(g.style, sc.styles.size() - 1)];
                    if (!styled_instance_reference(g, style, textures.at(g.texture), size,
                                                   threshold, spread, sc.margin, x + 0.5, y + 0.5,
                                                   acc))
                        continue;
                    for (int ch = 0; ch < 4; ++ch)
                        c[ch] = acc[ch] + (1 - acc[3]) * c[ch];
                    continue;
                }
                InstanceLayers l;
                if (!instance_layers_reference(g, sc.effects, textures.at(g.texture), size,
                                               threshold, spread, x + 0.5, y + 0.5, l))
                    continue;
                // The instance's layers over each other, then the result over the frame (with no
                // effects the fill alone: the same arithmetic as one "over").
                composite_layers(l, acc);
                for (int ch = 0; ch < 4; ++ch)
                    c[ch] = acc[ch] + (1 - acc[3]) * c[ch];
            }
        }
    return out;
}

std::vector<std::uint32_t> render_scene_reference(const Scene& sc,
                                                  const std::vector<std::vector<float>>& textures,
                                                  int size, float threshold, float spread) {
    const std::vector<double> c =
        render_scene_composite_reference(sc, textures, size, threshold, spread);
    std::vector<std::uint32_t> out(std::size_t(sc.width) * sc.height);
    for (std::size_t p = 0; p < out.size(); ++p)
        for (int ch = 0; ch < 4; ++ch)
            out[p] |=
                static_cast<std::uint32_t>(std::lround(std::clamp(c[p * 4 + ch], 0.0, 1.0) * 255))
                << (8 * ch);
    return out;
}

} // namespace noc

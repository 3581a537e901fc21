#include "noc/render/scene_backward_reference.hpp"

#include "noc/model/model_reference.hpp"
#include "noc/render/scene_reference.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

namespace {
// Adds g times the bilinear weights of sample point (u, v) to the texels it reads (texel
// centres, clamp to edge).
void scatter_bilinear(std::vector<double>& dtex, int size, double u, double v, double g) {
    double sx = u * size - 0.5, sy = v * size - 0.5;
    double fx0 = std::floor(sx), fy0 = std::floor(sy), fx = sx - fx0, fy = sy - fy0;
    int xs[2] = {std::clamp(int(fx0), 0, size - 1), std::clamp(int(fx0) + 1, 0, size - 1)};
    int ys[2] = {std::clamp(int(fy0), 0, size - 1), std::clamp(int(fy0) + 1, 0, size - 1)};
    double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
            dtex[std::size_t(ys[j]) * size + xs[i]] += g * wx[i] * wy[j];
}
} // namespace

SceneLossGradient scene_loss_backward_reference(const Scene& sc,
                                                const std::vector<std::vector<float>>& textures,
                                                int size, const std::vector<float>& target,
                                                double beta, double scale, float threshold,
                                                float spread) {
    const std::size_t pixels = std::size_t(sc.width) * sc.height;
    if (target.size() != pixels * 4)
        throw Error(ErrorKind::InvalidArgument, "scene backward: 4 target values a pixel");
    const std::vector<std::uint32_t> order = scene_draw_order(sc);
    SceneLossGradient out;
    for (const std::vector<float>& t : textures)
        out.texels.emplace_back(t.size(), 0.0);
    struct Layer {
        std::uint32_t instance;
        InstanceLayers l;
        double acc[4];
        double behind[4]; // the frame under this instance
    };
    std::vector<Layer> layers;
    for (int y = 0; y < sc.height; ++y)
        for (int x = 0; x < sc.width; ++x) {
            // Forward, keeping what every layer composited over.
            layers.clear();
            const double a0 = sc.background[3];
            double c[4] = {sc.background[0] * a0, sc.background[1] * a0, sc.background[2] * a0, a0};
            for (std::uint32_t i : order) {
                const GlyphInstance& g = sc.instances[i];
                Layer L;
                L.instance = i;
                if (!instance_layers_reference(g, sc.effects, textures.at(g.texture), size,
                                               threshold, spread, x + 0.5, y + 0.5, L.l))
                    continue;
                composite_layers(L.l, L.acc);
                std::copy(c, c + 4, L.behind);
                for (int ch = 0; ch < 4; ++ch)
                    c[ch] = L.acc[ch] + (1 - L.acc[3]) * c[ch];
                layers.push_back(L);
            }
            // The loss and its gradient at the frame.
            const std::size_t p = std::size_t(y) * sc.width + x;
            double G[4];
            for (int ch = 0; ch < 4; ++ch) {
                double d;
                out.loss += scale * ref_smooth_l1(c[ch] - target[p * 4 + ch], beta, &d);
                G[ch] = scale * d;
            }
            // Backward, near to far: c = acc + (1 − acc.a) · behind.
            for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
                double H[4] = {G[0], G[1], G[2], G[3]};
                for (int ch = 0; ch < 4; ++ch)
                    H[3] -= G[ch] * it->behind[ch];
                for (int ch = 0; ch < 4; ++ch)
                    G[ch] *= 1 - it->acc[3];
                // Through the instance's layers, last first: acc' = col·a + (1 − a)·acc.
                const InstanceLayers& l = it->l;
                double accs[5][4] = {};
                for (int k = 0; k < l.count; ++k) {
                    double a = l.color[k][3] * l.opacity[k];
                    for (int ch = 0; ch < 3; ++ch)
                        accs[k + 1][ch] = l.color[k][ch] * a + (1 - a) * accs[k][ch];
                    accs[k + 1][3] = a + (1 - a) * accs[k][3];
                }
                double d_main = 0, d_shadow = 0;
                for (int k = l.count - 1; k >= 0; --k) {
                    double a = l.color[k][3] * l.opacity[k];
                    double da = H[3] * (1 - accs[k][3]);
                    for (int ch = 0; ch < 3; ++ch)
                        da += H[ch] * (l.color[k][ch] - accs[k][ch]);
                    for (int ch = 0; ch < 4; ++ch)
                        H[ch] *= 1 - a;
                    double dop = da * l.color[k][3];
                    d_main += dop * l.d_main[k];
                    d_shadow += dop * l.d_shadow[k];
                }
                std::vector<double>& dtex = out.texels[sc.instances[it->instance].texture];
                if (d_main != 0) scatter_bilinear(dtex, size, l.u, l.v, d_main);
                if (d_shadow != 0) scatter_bilinear(dtex, size, l.shadow_u, l.shadow_v, d_shadow);
            }
        }
    return out;
}

} // namespace noc

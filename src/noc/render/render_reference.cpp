#include "noc/render/render_reference.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace noc {

void check_render_sizes(std::size_t texels, int tex_size, int out_w, int out_h) {
    if (tex_size < 1 || tex_size > 16384 || out_w < 1 || out_h < 1 || out_w > 65536 ||
        out_h > 65536)
        throw Error(ErrorKind::InvalidArgument, "render: texture size " + std::to_string(tex_size) +
                                                    " or output size " + std::to_string(out_w) +
                                                    "x" + std::to_string(out_h) + " out of range");
    if (texels != static_cast<std::size_t>(tex_size) * tex_size)
        throw Error(ErrorKind::InvalidArgument, "render: texture holds " + std::to_string(texels) +
                                                    " texels, expected " +
                                                    std::to_string(tex_size) + "^2");
}

float render_pixels_per_texel(const RenderSettings& s, int tex_size, int out_w, int out_h) {
    if (s.pixels_per_texel > 0) return s.pixels_per_texel;
    // Non-square outputs take the smaller scale: the softer of the two edges.
    return static_cast<float>(std::min(out_w, out_h)) / static_cast<float>(tex_size);
}

std::vector<float> render_alpha_reference(const std::vector<float>& texture, int tex_size,
                                          int out_w, int out_h, const RenderSettings& s) {
    check_render_sizes(texture.size(), tex_size, out_w, out_h);
    double k = render_pixels_per_texel(s, tex_size, out_w, out_h);
    std::vector<float> out(static_cast<std::size_t>(out_w) * out_h);
    for (int y = 0; y < out_h; ++y)
        for (int x = 0; x < out_w; ++x) {
            // Texel-centre convention: texel i covers [i, i + 1) with its value at i + 0.5.
            double sdf =
                bilinear_reference(texture.data(), tex_size, (x + 0.5) / out_w * tex_size - 0.5,
                                   (y + 0.5) / out_h * tex_size - 0.5);
            double o = std::clamp(
                (sdf - s.threshold) * 2.0 * s.spread * fill_pixels_per_texel(k, s.spread) + 0.5,
                0.0, 1.0);
            out[static_cast<std::size_t>(y) * out_w + x] =
                static_cast<float>(s.foreground * o + s.background * (1 - o));
        }
    return out;
}

std::vector<double> render_alpha_backward_reference(const std::vector<float>& texture, int tex_size,
                                                    int out_w, int out_h, const RenderSettings& s,
                                                    const std::vector<float>& dout) {
    check_render_sizes(texture.size(), tex_size, out_w, out_h);
    if (dout.size() != static_cast<std::size_t>(out_w) * out_h)
        throw Error(ErrorKind::InvalidArgument, "render backward: one gradient per pixel");
    const double slope =
        2.0 * s.spread *
        fill_pixels_per_texel(render_pixels_per_texel(s, tex_size, out_w, out_h), s.spread);
    std::vector<double> dtex(texture.size(), 0.0);
    for (int y = 0; y < out_h; ++y)
        for (int x = 0; x < out_w; ++x) {
            double sx = (x + 0.5) / out_w * tex_size - 0.5, sy = (y + 0.5) / out_h * tex_size - 0.5;
            double o =
                (bilinear_reference(texture.data(), tex_size, sx, sy) - s.threshold) * slope + 0.5;
            if (o <= 0 || o >= 1) continue;
            double g = dout[static_cast<std::size_t>(y) * out_w + x] *
                       (s.foreground - s.background) * slope;
            double fx0 = std::floor(sx), fy0 = std::floor(sy), fx = sx - fx0, fy = sy - fy0;
            int xs[2] = {std::clamp(int(fx0), 0, tex_size - 1),
                         std::clamp(int(fx0) + 1, 0, tex_size - 1)};
            int ys[2] = {std::clamp(int(fy0), 0, tex_size - 1),
                         std::clamp(int(fy0) + 1, 0, tex_size - 1)};
            double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy};
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 2; ++i)
                    dtex[static_cast<std::size_t>(ys[j]) * tex_size + xs[i]] += g * wx[i] * wy[j];
        }
    return dtex;
}

} // namespace noc

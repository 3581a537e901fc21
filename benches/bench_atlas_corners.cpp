// Corners of SDF and MSDF atlases: a font's atlas of glyphs with sharp corners built by
// atlas_from_font (what `noc atlas --type T` writes) for each type, every glyph reconstructed
// magnified (x8 by default) the way examples/atlas_render.py draws it (bilinear samples of the
// page clamped to its edge, the median of R, G, B for msdf and mtsdf or the one channel, the
// opacity clamp((v - 0.5) * distanceRange * magnification + 0.5, 0, 1)) over the glyph's quad,
// and scored against the exact area coverage of the outline at the magnified pixels
// (geometry/coverage_reference) with eval/metrics' PSNR: over every quad pixel, and over the
// pixels within one atlas pixel of a corner (where the outline turns by more than the edge
// colouring's threshold, about 8 degrees).
//
//   bench_atlas_corners [--font F] [--chars C] [--size PX] [--pxrange PX] [--mag M] [--device D]
#include "bench_util.hpp"
#include "support/test_helpers.hpp"

#include "noc/atlas/atlas_builder.hpp"
#include "noc/eval/metrics.hpp"
#include "noc/font/char_set.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/geometry/edge_colouring.hpp"
#include "noc/geometry/glyph_fit.hpp"
#include "noc/geometry/segment_math.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace noc;

namespace {

// What examples/atlas_render.py's bilinear() does: pixel i's centre at i + 0.5, clamped.
double sample(const std::vector<float>& page, int w, int h, int channels, int c, double x,
              double y) {
    const double fx = x - 0.5, fy = y - 0.5;
    const double x0 = std::floor(fx), y0 = std::floor(fy);
    const double tx = fx - x0, ty = fy - y0;
    auto at = [&](double xx, double yy) {
        const int xi = std::clamp(int(xx), 0, w - 1), yi = std::clamp(int(yy), 0, h - 1);
        return double(page[(std::size_t(yi) * w + xi) * channels + c]);
    };
    const double top = at(x0, y0) * (1 - tx) + at(x0 + 1, y0) * tx;
    const double bottom = at(x0, y0 + 1) * (1 - tx) + at(x0 + 1, y0 + 1) * tx;
    return top * (1 - ty) + bottom * ty;
}

double value(const Atlas& a, const AtlasGlyph& g, double x, double y) {
    const AtlasPage& p = a.layout.pages[std::size_t(g.page)];
    const std::vector<float>& page = a.images.pages[std::size_t(g.page)];
    const int ch = a.images.channels;
    const double px = g.x + x, py = g.y + (g.height - y); // y up in the box, down in the page
    if (ch == 1) return sample(page, p.width, p.height, 1, 0, px, py);
    double r = sample(page, p.width, p.height, ch, 0, px, py);
    double gg = sample(page, p.width, p.height, ch, 1, px, py);
    double b = sample(page, p.width, p.height, ch, 2, px, py);
    return std::max(std::min(r, gg), std::min(std::max(r, gg), b));
}

struct Score {
    std::vector<float> all_ref, all_got, corner_ref, corner_got;
};

} // namespace

int main(int argc, char** argv) {
    bench::Options opt(argc, argv);
    const std::string font_file = opt.get("--font", "Arimo-Regular.ttf");
    const std::string chars_text = opt.get("--chars", "AEFHKMNVWXZkvwxz147");
    const double size = opt.get_float("--size", 32), pxrange = opt.get_float("--pxrange", 4);
    const int mag = opt.get_int("--mag", 8, 1);
    try {
        Runtime rt(opt.get("--device"));
        const FontFace font(test::font_path(font_file));
        const std::vector<char32_t> chars = parse_char_set(chars_text);
        std::printf("device: %s\n%s, %s at %g px/em, range %g px, magnified x%d against exact "
                    "coverage\n\n",
                    rt.info().name.c_str(), font_file.c_str(), chars_text.c_str(), size, pxrange,
                    mag);
        std::printf("| type  | PSNR all (dB) | PSNR corners (dB) | RMS corners (/255) | quad px "
                    "| corner px | build (s) |\n|---|---|---|---|---|---|---|\n");
        for (AtlasType type :
             {AtlasType::Sdf, AtlasType::Psdf, AtlasType::Msdf, AtlasType::Mtsdf}) {
            AtlasOptions options;
            options.settings.type = type;
            options.settings.size = size;
            options.settings.pxrange = pxrange;
            options.kerning = false;
            const double t0 = bench::now_s();
            Atlas a = atlas_from_font(rt, font, chars, options);
            const double build_s = bench::now_s() - t0;
            Score s;
            for (const AtlasGlyph& g : a.layout.glyphs) {
                if (!g.has_box()) continue;
                const GlyphOutline o = font.load_char(g.codepoint);
                const PreparedShape shape = box_shape(a.layout, g, o.shape);
                // Corners of the outline in box pixels.
                GlyphFit fit;
                fit.scale = a.layout.scale();
                fit.offset = {-double(g.left), -double(g.bottom)};
                const Shape boxed = transform_shape(o.shape, fit);
                std::vector<Vec2> corners;
                for (const Contour& c : boxed.contours)
                    for (std::size_t i = 0; i < c.segments.size(); ++i) {
                        const Segment& prev =
                            c.segments[(i + c.segments.size() - 1) % c.segments.size()];
                        if (is_corner(segment_derivative(prev, 1),
                                      segment_derivative(c.segments[i], 0)))
                            corners.push_back(c.segments[i].start());
                    }
                const int S = std::max(g.width, g.height);
                const std::vector<float> cov = coverage_reference(shape, S, S * mag, S * mag);
                for (int j = 0; j < S * mag; ++j)
                    for (int i = 0; i < S * mag; ++i) {
                        const double x = (i + 0.5) / mag, y = S - (j + 0.5) / mag;
                        // The quad runs through the centres of the box's edge pixels.
                        if (x < 0.5 || x > g.width - 0.5 || y < 0.5 || y > g.height - 0.5) continue;
                        const double v = value(a, g, x, y);
                        const float alpha = static_cast<float>(
                            std::clamp((v - 0.5) * pxrange * mag + 0.5, 0.0, 1.0));
                        const float ref = cov[std::size_t(j) * S * mag + i];
                        s.all_ref.push_back(ref);
                        s.all_got.push_back(alpha);
                        bool near = false;
                        for (Vec2 c : corners)
                            near = near || std::hypot(c.x - x, c.y - y) <= 1.0;
                        if (near) {
                            s.corner_ref.push_back(ref);
                            s.corner_got.push_back(alpha);
                        }
                    }
            }
            std::printf("| %-5s | %.2f | %.2f | %.2f | %zu | %zu | %.2f |\n", atlas_type_name(type),
                        psnr(s.all_got, s.all_ref), psnr(s.corner_got, s.corner_ref),
                        255 * rmse(s.corner_got, s.corner_ref), s.all_ref.size(),
                        s.corner_ref.size(), build_s);
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_atlas_corners: %s\n", e.what());
        return 1;
    }
}

#include "noc/style/style_reference.hpp"

#include "noc/style/style_math.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace noc {

namespace {

struct Rgba {
    double c[4];
};

double clamp01(double x) {
    return std::clamp(x, 0.0, 1.0);
}

std::int32_t floor_int(double x) {
    const double f = std::floor(x);
    if (f <= -2147483648.0) return INT32_MIN;
    if (f >= 2147483647.0) return INT32_MAX;
    return static_cast<std::int32_t>(f);
}

double unit(std::uint32_t h) {
    return double(h >> 8) / 16777216.0;
}

double value_noise(double x, double y, std::uint32_t seed) {
    const double fx = std::floor(x), fy = std::floor(y);
    const std::int32_t ix = floor_int(x), iy = floor_int(y);
    const double tx = x - fx, ty = y - fy;
    const double wx = tx * tx * (3 - 2 * tx), wy = ty * ty * (3 - 2 * ty);
    // Lattice neighbours wrap like the kernel's 32-bit integers.
    auto at = [&](std::int32_t dx, std::int32_t dy) {
        return unit(style_lattice_hash(std::int32_t(std::uint32_t(ix) + std::uint32_t(dx)),
                                       std::int32_t(std::uint32_t(iy) + std::uint32_t(dy)), seed));
    };
    const double a = at(0, 0) + (at(1, 0) - at(0, 0)) * wx;
    const double b = at(0, 1) + (at(1, 1) - at(0, 1)) * wx;
    return a + (b - a) * wy;
}

double gradient_noise(double x, double y, std::uint32_t seed) {
    const double fx = std::floor(x), fy = std::floor(y);
    const std::int32_t ix = floor_int(x), iy = floor_int(y);
    const double tx = x - fx, ty = y - fy;
    auto fade = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
    auto corner = [&](std::int32_t cx, std::int32_t cy, double dx, double dy) {
        const std::uint32_t h =
            style_lattice_hash(std::int32_t(std::uint32_t(ix) + std::uint32_t(cx)),
                               std::int32_t(std::uint32_t(iy) + std::uint32_t(cy)), seed);
        const double gx = double(h & 0xffffu) * (2.0 / 65535.0) - 1;
        const double gy = double(h >> 16) * (2.0 / 65535.0) - 1;
        return gx * dx + gy * dy;
    };
    const double wx = fade(tx), wy = fade(ty);
    const double n00 = corner(0, 0, tx, ty), n10 = corner(1, 0, tx - 1, ty);
    const double n01 = corner(0, 1, tx, ty - 1), n11 = corner(1, 1, tx - 1, ty - 1);
    const double a = n00 + (n10 - n00) * wx, b = n01 + (n11 - n01) * wx;
    return clamp01(0.5 + 0.5 * (a + (b - a) * wy));
}

Rgba ramp(const std::vector<ColorStop>& stops, double t) {
    Rgba c{{stops[0].color[0], stops[0].color[1], stops[0].color[2], stops[0].color[3]}};
    for (std::size_t i = 1; i < stops.size(); ++i) {
        const double gap =
            std::max(double(stops[i].position) - double(stops[i - 1].position), 1e-6);
        // The generated code multiplies by the reciprocal as a float literal.
        const double w = clamp01((t - stops[i - 1].position) * double(float(1.0 / gap)));
        for (int k = 0; k < 4; ++k)
            c.c[k] += (stops[i].color[k] - c.c[k]) * w;
    }
    return c;
}

Rgba image_sample(const StyleImage& im, double qx, double qy) {
    const double m = max_image_coord();
    const double x = std::clamp(qx, -m, m) * im.width - 0.5;
    const double y = std::clamp(qy, -m, m) * im.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double tx = x - x0, ty = y - y0;
    auto texel = [&](long ix, long iy, int k) {
        ix %= im.width;
        iy %= im.height;
        if (ix < 0) ix += im.width;
        if (iy < 0) iy += im.height;
        return double(im.rgba[(std::size_t(iy) * im.width + std::size_t(ix)) * 4 + k]);
    };
    const long ix = long(x0), iy = long(y0);
    Rgba c;
    for (int k = 0; k < 4; ++k) {
        const double a = texel(ix, iy, k), b = texel(ix + 1, iy, k);
        const double cc = texel(ix, iy + 1, k), d = texel(ix + 1, iy + 1, k);
        const double top = a + (b - a) * tx, bottom = cc + (d - cc) * tx;
        c.c[k] = top + (bottom - top) * ty;
    }
    return c;
}

double texels(const StyleLength& l, const StylePixel& p) {
    return l.unit == StyleUnit::Em ? double(l.value) * p.em_texels : double(l.value) / p.kpx;
}

void source(const StyleGraph& g, const StyleNode& n, const StylePixel& p, Rgba& c) {
    if (n.kind == NodeKind::Solid) {
        for (int k = 0; k < 4; ++k)
            c.c[k] = n.color[k];
        return;
    }
    const FillTransform f = fill_transform(n);
    const double x = n.space == FillSpace::Glyph ? p.u : p.px;
    const double y = n.space == FillSpace::Glyph ? p.v : p.py;
    const double qx = f.m[0] * x + f.m[1] * y + f.m[2];
    const double qy = f.m[3] * x + f.m[4] * y + f.m[5];
    double t = 0;
    switch (n.kind) {
    case NodeKind::LinearGradient:
        t = qx;
        break;
    case NodeKind::RadialGradient:
        t = 2 * std::hypot(qx - 0.5, qy - 0.5);
        break;
    case NodeKind::ValueNoise:
        t = value_noise(qx, qy, n.seed);
        break;
    case NodeKind::GradientNoise:
        t = gradient_noise(qx, qy, n.seed);
        break;
    case NodeKind::Checker: {
        const double m = max_checker_coord();
        const std::int32_t par =
            (floor_int(std::clamp(qx, -m, m)) + floor_int(std::clamp(qy, -m, m))) & 1;
        for (int k = 0; k < 4; ++k)
            c.c[k] = par ? n.color2[k] : n.color[k];
        return;
    }
    case NodeKind::Image:
        c = image_sample(g.images[n.image], qx, qy);
        return;
    default:
        break;
    }
    c = ramp(n.stops, t);
}

double band(const StyleNode& n, const StylePixel& p, double d) {
    const double r = p.spread;
    switch (n.kind) {
    case NodeKind::Fill:
        return p.fill_opacity;
    case NodeKind::Outline: {
        const double w = std::min(texels(n.width, p), max_outline_texels(r));
        return clamp01((d + w) * p.kpx + 0.5);
    }
    case NodeKind::OuterGlow:
    case NodeKind::InnerGlow: {
        const double w =
            std::max(std::min(texels(n.width, p), max_glow_texels(r)), min_glow_texels());
        if (n.kind == NodeKind::OuterGlow) {
            const double gl = clamp01(1 + d / w);
            return gl * gl;
        }
        const double gl = clamp01(1 - d / w);
        return gl * gl * p.fill_opacity;
    }
    case NodeKind::DropShadow:
    case NodeKind::InnerShadow: {
        const double m = max_offset_texels(p.margin);
        const double dx = std::clamp(texels(n.shift[0], p), -m, m);
        const double dy = std::clamp(texels(n.shift[1], p), -m, m);
        const double ramp =
            std::max(std::min(texels(n.width, p), max_softness_texels(r)), 1 / p.kpx);
        const double ss = clamp01(
            (p.sdf(p.u - dx / p.size, p.v - dy / p.size) - p.threshold) * 2 * r / ramp + 0.5);
        return n.kind == NodeKind::DropShadow ? ss : (1 - ss) * p.fill_opacity;
    }
    default:
        return 1;
    }
}

void edge_ramp(const StyleNode& n, const StylePixel& p, double d, Rgba& c) {
    const double t = n.width.unit == StyleUnit::Em ? d / p.em_texels : d * p.kpx;
    const Rgba e = ramp(n.stops, t);
    for (int k = 0; k < 3; ++k)
        c.c[k] += (e.c[k] - c.c[k]) * e.c[3];
}

void bevel(const StyleNode& n, const StylePixel& p, double d, Rgba& c) {
    const double r = p.spread, s = 1.0 / p.size;
    const double depth = std::clamp(texels(n.width, p), min_bevel_texels(), max_bevel_texels(r));
    const double gx = (p.sdf(p.u + s, p.v) - p.sdf(p.u - s, p.v)) * r;
    const double gy = (p.sdf(p.u, p.v + s) - p.sdf(p.u, p.v - s)) * r;
    const double x = clamp01(d / depth);
    const double m = 6 * x * (1 - x) / depth;
    const double nx = -m * gx, ny = -m * gy, nl = 1 / std::sqrt(nx * nx + ny * ny + 1);
    const BevelLight bl = bevel_light(n);
    const double *L = bl.L, *H = bl.H, flat = bl.flat;
    const double dif = std::max((L[0] * nx + L[1] * ny + L[2]) * nl, 0.0) / flat;
    const double sp =
        std::pow(std::max((H[0] * nx + H[1] * ny + H[2]) * nl, 0.0), n.shininess) * n.specular;
    const double shade = n.ambient + (1 - double(n.ambient)) * dif;
    for (int k = 0; k < 3; ++k)
        c.c[k] = clamp01(c.c[k] * shade + sp);
}

} // namespace

void style_reference(const StyleGraph& g, const StylePixel& p, double acc[4]) {
    std::fill(acc, acc + 4, 0.0);
    const double d = (p.sdf(p.u, p.v) - p.threshold) * 2 * p.spread;
    for (const StyleLayer& L : g.layers) {
        Rgba c{{p.color[0], p.color[1], p.color[2], p.color[3]}};
        double cov = 1;
        bool any_band = false;
        for (const StyleNode& n : L.nodes)
            any_band = any_band || is_band(n.kind);
        if (!any_band) cov = p.fill_opacity;
        for (const StyleNode& n : L.nodes) {
            if (is_fill_source(n.kind))
                source(g, n, p, c);
            else if (is_band(n.kind))
                cov *= band(n, p, d);
            else if (n.kind == NodeKind::EdgeRamp)
                edge_ramp(n, p, d, c);
            else if (n.kind == NodeKind::Bevel)
                bevel(n, p, d, c);
        }
        const double a = c.c[3] * cov * L.opacity;
        const double ab = acc[3];
        for (int k = 0; k < 3; ++k) {
            const double A = acc[k], C = c.c[k];
            double abB = ab * C; // over
            if (L.blend == BlendMode::Multiply)
                abB = A * C;
            else if (L.blend == BlendMode::Screen)
                abB = A + ab * C - A * C;
            else if (L.blend == BlendMode::Add)
                abB = std::min(ab, A + ab * C);
            acc[k] = a * C * (1 - ab) + (1 - a) * A + a * abB;
        }
        acc[3] = a + (1 - a) * ab;
    }
}

} // namespace noc

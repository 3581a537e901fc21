#include "noc/style/style_codegen.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/style/style_math.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace noc {

namespace {

// A float literal that reads back as exactly `x` (hexadecimal, C99 and OpenCL C).
std::string lit(double x) {
    char b[64];
    std::snprintf(b, sizeof b, "%af", static_cast<double>(static_cast<float>(x)));
    return std::string("(") + b + ")";
}

// A limit of style_math.hpp for the frame's spread r, the generated functions' `spread`: r less
// the limit's fixed inset, read off the function, so the kernel clamps where the twin does.
std::string spread_limit(double (*limit)(double spread)) {
    return "(spread - " + lit(-limit(0)) + ")";
}

std::string lit_u(std::uint32_t x) {
    return std::to_string(x) + "u";
}

// The two shading shapes differ in their types and in how they sample.
struct Shape {
    std::string T, I, U, sfx; // float/int/uint or float16/int16/uint16; helper suffix
    bool span = false;
    // The SDF at texture point (u, v): expressions in the generated function's names.
    std::string sample(const std::string& u, const std::string& v) const {
        return span ? "noc_span_sample(tex, size, " + u + ", " + v + ")"
                    : "noc_pool_sample(NOC_POOL_PASS, word, size, " + u + ", " + v + ")";
    }
};

// Helpers each shape's generated code calls: hashes, noises, image sampling (written once as a
// template over the shape's types).
const char* kHelpers = R"CL(
__attribute__((always_inline)) $U noc_style_hash$S($U x) {
    x ^= x >> 16;
    x *= NOC_HASH_MUL1;
    x ^= x >> 15;
    x *= NOC_HASH_MUL2;
    x ^= x >> 16;
    return x;
}
__attribute__((always_inline)) $U noc_style_lattice$S($I ix, $I iy, uint seed) {
    return noc_style_hash$S(as_$U(ix) ^ noc_style_hash$S(as_$U(iy) ^ seed));
}
__attribute__((always_inline)) $T noc_style_unit$S($U h) {
    return convert_$T(h >> 8) * (1.0f / 16777216.0f);
}
// Value noise in [0, 1): the lattice values, bilinear with smoothstep weights.
__attribute__((always_inline)) $T noc_style_value_noise$S($T x, $T y, uint seed) {
    $T fx = floor(x), fy = floor(y);
    $I ix = convert_$I_sat(fx), iy = convert_$I_sat(fy);
    $T tx = x - fx, ty = y - fy;
    $T wx = tx * tx * (3.0f - 2.0f * tx), wy = ty * ty * (3.0f - 2.0f * ty);
    $T v00 = noc_style_unit$S(noc_style_lattice$S(ix, iy, seed));
    $T v10 = noc_style_unit$S(noc_style_lattice$S(ix + 1, iy, seed));
    $T v01 = noc_style_unit$S(noc_style_lattice$S(ix, iy + 1, seed));
    $T v11 = noc_style_unit$S(noc_style_lattice$S(ix + 1, iy + 1, seed));
    $T a = v00 + (v10 - v00) * wx, b = v01 + (v11 - v01) * wx;
    return a + (b - a) * wy;
}
// Gradient noise mapped to [0, 1]: lattice gradients in [-1, 1]^2, quintic fade.
__attribute__((always_inline)) $T noc_style_corner$S($I ix, $I iy, uint seed, $T dx, $T dy) {
    $U h = noc_style_lattice$S(ix, iy, seed);
    $T gx = convert_$T(h & 0xffffu) * (2.0f / 65535.0f) - 1.0f;
    $T gy = convert_$T(h >> 16) * (2.0f / 65535.0f) - 1.0f;
    return gx * dx + gy * dy;
}
__attribute__((always_inline)) $T noc_style_gradient_noise$S($T x, $T y, uint seed) {
    $T fx = floor(x), fy = floor(y);
    $I ix = convert_$I_sat(fx), iy = convert_$I_sat(fy);
    $T tx = x - fx, ty = y - fy;
    $T wx = tx * tx * tx * (tx * (tx * 6.0f - 15.0f) + 10.0f);
    $T wy = ty * ty * ty * (ty * (ty * 6.0f - 15.0f) + 10.0f);
    $T n00 = noc_style_corner$S(ix, iy, seed, tx, ty);
    $T n10 = noc_style_corner$S(ix + 1, iy, seed, tx - 1.0f, ty);
    $T n01 = noc_style_corner$S(ix, iy + 1, seed, tx, ty - 1.0f);
    $T n11 = noc_style_corner$S(ix + 1, iy + 1, seed, tx - 1.0f, ty - 1.0f);
    $T a = n00 + (n10 - n00) * wx, b = n01 + (n11 - n01) * wx;
    return clamp(0.5f + 0.5f * (a + (b - a) * wy), 0.0f, 1.0f);
}
)CL";

// Image sampling: bilinear between texel centres, repeating, straight RGBA; $M: style_math's
// max_image_coord.
const char* kImageHelpers = R"CL(
__attribute__((always_inline)) float4 noc_style_texel(__global const float* img, int w, int h,
                                                      int x, int y) {
    x %= w;
    y %= h;
    x += x < 0 ? w : 0;
    y += y < 0 ? h : 0;
    return vload4(y * w + x, img);
}
__attribute__((always_inline)) float4 noc_style_image(__global const float* img, int w, int h,
                                                      float qx, float qy) {
    float x = clamp(qx, -$M, $M) * (float)w - 0.5f;
    float y = clamp(qy, -$M, $M) * (float)h - 0.5f;
    float x0 = floor(x), y0 = floor(y);
    float tx = x - x0, ty = y - y0;
    int ix = (int)x0, iy = (int)y0;
    float4 a = noc_style_texel(img, w, h, ix, iy), b = noc_style_texel(img, w, h, ix + 1, iy);
    float4 c = noc_style_texel(img, w, h, ix, iy + 1);
    float4 d = noc_style_texel(img, w, h, ix + 1, iy + 1);
    float4 top = a + (b - a) * tx, bottom = c + (d - c) * tx;
    return top + (bottom - top) * ty;
}
__attribute__((always_inline)) void noc_style_image1(__global const float* img, int w, int h,
                                                     float qx, float qy, float* r, float* g,
                                                     float* b, float* a) {
    float4 c = noc_style_image(img, w, h, qx, qy);
    *r = c.x;
    *g = c.y;
    *b = c.z;
    *a = c.w;
}
__attribute__((always_inline)) void noc_style_image16(__global const float* img, int w, int h,
                                                      float16 qx, float16 qy, float16* r,
                                                      float16* g, float16* b, float16* a) {
    float xs[16], ys[16], rs[16], gs[16], bs[16], al[16];
    vstore16(qx, 0, xs);
    vstore16(qy, 0, ys);
    for (int l = 0; l < 16; ++l) {
        float4 c = noc_style_image(img, w, h, xs[l], ys[l]);
        rs[l] = c.x;
        gs[l] = c.y;
        bs[l] = c.z;
        al[l] = c.w;
    }
    *r = vload16(0, rs);
    *g = vload16(0, gs);
    *b = vload16(0, bs);
    *a = vload16(0, al);
}
)CL";

void replace_all(std::string& text, const std::string& from, const std::string& to) {
    for (std::size_t p = text.find(from); p != std::string::npos;
         p = text.find(from, p + to.size()))
        text.replace(p, from.size(), to);
}

std::string instantiate(std::string text, const Shape& sh) {
    replace_all(text, "$T", sh.T);
    replace_all(text, "$I", sh.I);
    replace_all(text, "$U", sh.U);
    replace_all(text, "$S", sh.sfx);
    return text;
}

// Generated statements for one graph, in one shape.
class Writer {
  public:
    // The node's numbers are read from the data buffer at `values_at` onwards (after the
    // images), in the order the writer meets them, so graphs of the same shape share their code
    // (and its build) whatever their numbers; with `values`, the writer also collects them.
    Writer(const Shape& sh, const std::vector<std::size_t>& image_offsets, double margin,
           std::size_t values_at = 0, std::vector<float>* values = nullptr)
        : sh_(sh), offsets_(image_offsets), margin_(margin), values_at_(values_at),
          values_(values) {}
    std::string out;
    std::size_t values_read() const { return value_count_; }

    void graph(const StyleGraph& g) {
        for (std::size_t li = 0; li < g.layers.size(); ++li)
            layer(g, g.layers[li], li);
    }

  private:
    const Shape& sh_;
    const std::vector<std::size_t>& offsets_;
    double margin_;
    std::size_t values_at_;
    std::vector<float>* values_;
    std::size_t value_count_ = 0;
    int tmp_ = 0;

    // A node's number: the float the literal would be, read from the data buffer. (A bevel's
    // shininess stays a literal, as seeds do: pow with a constant exponent compiles to far less.)
    std::string num(double x) {
        if (values_) values_->push_back(static_cast<float>(x));
        return "(sdata[" + std::to_string(values_at_ + value_count_++) + "])";
    }

    std::string T() const { return sh_.T; }
    std::string fresh(const char* base) { return std::string(base) + std::to_string(tmp_++); }
    void line(const std::string& s) { out += "        " + s + "\n"; }

    // A length in texels, clamped to [lo, hi] (lo may be the pixel floor 1 / kpx).
    std::string texels(const StyleLength& l) {
        return l.unit == StyleUnit::Em ? "(" + num(l.value) + " * emt)"
                                       : "(" + num(l.value) + " / kpx)";
    }

    // A ramp over t into (r, g, b, a) variables named by prefix.
    void ramp(const std::vector<ColorStop>& stops, const std::string& t, const std::string& p) {
        const float* c0 = stops[0].color;
        line(T() + " " + p + "r = " + num(c0[0]) + ", " + p + "g = " + num(c0[1]) + ", " + p +
             "b = " + num(c0[2]) + ", " + p + "a = " + num(c0[3]) + ";");
        for (std::size_t i = 1; i < stops.size(); ++i) {
            const double gap =
                std::max(double(stops[i].position) - double(stops[i - 1].position), 1e-6);
            const std::string w = fresh("w");
            line(T() + " " + w + " = clamp((" + t + " - " + num(stops[i - 1].position) + ") * " +
                 num(1.0 / gap) + ", 0.0f, 1.0f);");
            const char* ch[4] = {"r", "g", "b", "a"};
            for (int k = 0; k < 4; ++k)
                line(p + ch[k] + " = " + p + ch[k] + " + (" + num(stops[i].color[k]) + " - " + p +
                     ch[k] + ") * " + w + ";");
        }
    }

    void source(const StyleGraph& g, const StyleNode& n) {
        if (n.kind == NodeKind::Solid) {
            line("cr = " + num(n.color[0]) + "; cg = " + num(n.color[1]) +
                 "; cb = " + num(n.color[2]) + "; ca = " + num(n.color[3]) + ";");
            return;
        }
        const FillTransform ft = fill_transform(n);
        const std::string x = n.space == FillSpace::Glyph ? "u" : "px";
        const std::string y = n.space == FillSpace::Glyph ? "v" : "((" + T() + ")(py))";
        const std::string qx = fresh("qx"), qy = fresh("qy");
        line(T() + " " + qx + " = " + num(ft.m[0]) + " * " + x + " + " + num(ft.m[1]) + " * " + y +
             " + " + num(ft.m[2]) + ";");
        line(T() + " " + qy + " = " + num(ft.m[3]) + " * " + x + " + " + num(ft.m[4]) + " * " + y +
             " + " + num(ft.m[5]) + ";");
        std::string t;
        switch (n.kind) {
        case NodeKind::LinearGradient:
            t = qx;
            break;
        case NodeKind::RadialGradient:
            t = "(2.0f * sqrt((" + qx + " - 0.5f) * (" + qx + " - 0.5f) + (" + qy + " - 0.5f) * (" +
                qy + " - 0.5f)))";
            break;
        case NodeKind::ValueNoise:
            t = "noc_style_value_noise" + sh_.sfx + "(" + qx + ", " + qy + ", " + lit_u(n.seed) +
                ")";
            break;
        case NodeKind::GradientNoise:
            t = "noc_style_gradient_noise" + sh_.sfx + "(" + qx + ", " + qy + ", " + lit_u(n.seed) +
                ")";
            break;
        case NodeKind::Checker: {
            const std::string par = fresh("par"), c = lit(max_checker_coord());
            line(sh_.I + " " + par + " = (convert_" + sh_.I + "_sat(floor(clamp(" + qx + ", -" + c +
                 ", " + c + "))) + convert_" + sh_.I + "_sat(floor(clamp(" + qy + ", -" + c + ", " +
                 c + ")))) & 1;");
            const std::string w = fresh("w");
            line(T() + " " + w + " = convert_" + T() + "(" + par + ");");
            const char* ch[4] = {"r", "g", "b", "a"};
            for (int k = 0; k < 4; ++k)
                line(std::string("c") + ch[k] + " = " + num(n.color[k]) + " + (" +
                     num(n.color2[k]) + " - " + num(n.color[k]) + ") * " + w + ";");
            return;
        }
        case NodeKind::Image: {
            const StyleImage& im = g.images[n.image];
            line("noc_style_image" + sh_.sfx + "(sdata + " + std::to_string(offsets_[n.image]) +
                 ", " + std::to_string(im.width) + ", " + std::to_string(im.height) + ", " + qx +
                 ", " + qy + ", &cr, &cg, &cb, &ca);");
            return;
        }
        default:
            break;
        }
        const std::string p = fresh("s");
        ramp(n.stops, t, p);
        line("cr = " + p + "r; cg = " + p + "g; cb = " + p + "b; ca = " + p + "a;");
    }

    // One band's coverage into `cov` (assigned when first, multiplied after).
    void band(const StyleNode& n, bool& first) {
        std::string o;
        switch (n.kind) {
        case NodeKind::Fill:
            o = "fo";
            break;
        case NodeKind::Outline: {
            const std::string w = fresh("ow");
            line("float " + w + " = fmin(" + texels(n.width) + ", " +
                 spread_limit(max_outline_texels) + ");");
            o = "clamp((d + " + w + ") * kpx + 0.5f, 0.0f, 1.0f)";
            break;
        }
        case NodeKind::OuterGlow:
        case NodeKind::InnerGlow: {
            const std::string w = fresh("gw"), gl = fresh("gl");
            line("float " + w + " = fmax(fmin(" + texels(n.width) + ", " +
                 spread_limit(max_glow_texels) + "), " + lit(min_glow_texels()) + ");");
            if (n.kind == NodeKind::OuterGlow) {
                line(T() + " " + gl + " = clamp(1.0f + d / " + w + ", 0.0f, 1.0f);");
                o = "(" + gl + " * " + gl + ")";
            } else {
                line(T() + " " + gl + " = clamp(1.0f - d / " + w + ", 0.0f, 1.0f);");
                o = "(" + gl + " * " + gl + " * fo)";
            }
            break;
        }
        case NodeKind::DropShadow:
        case NodeKind::InnerShadow: {
            const std::string dx = fresh("dx"), dy = fresh("dy"), rp = fresh("rp"),
                              ss = fresh("ss");
            const std::string m = lit(max_offset_texels(margin_));
            line("float " + dx + " = clamp(" + texels(n.shift[0]) + ", -" + m + ", " + m + ");");
            line("float " + dy + " = clamp(" + texels(n.shift[1]) + ", -" + m + ", " + m + ");");
            line("float " + rp + " = fmax(fmin(" + texels(n.width) + ", " +
                 spread_limit(max_softness_texels) + "), 1.0f / kpx);");
            line(T() + " " + ss + " = clamp((" +
                 sh_.sample("u - " + dx + " / (float)size", "v - " + dy + " / (float)size") +
                 " - threshold) * 2.0f * spread / " + rp + " + 0.5f, 0.0f, 1.0f);");
            o = n.kind == NodeKind::DropShadow ? ss : "((1.0f - " + ss + ") * fo)";
            break;
        }
        default:
            return;
        }
        if (first)
            line("cov = " + o + ";");
        else
            line("cov = cov * " + o + ";");
        first = false;
    }

    void edge_ramp(const StyleNode& n) {
        const std::string t = fresh("et");
        line(T() + " " + t + " = " + (n.width.unit == StyleUnit::Em ? "d / emt" : "d * kpx") + ";");
        const std::string p = fresh("e");
        ramp(n.stops, t, p);
        line("cr = cr + (" + p + "r - cr) * " + p + "a;");
        line("cg = cg + (" + p + "g - cg) * " + p + "a;");
        line("cb = cb + (" + p + "b - cb) * " + p + "a;");
    }

    void bevel(const StyleNode& n) {
        // The normal of a height rising smoothly from the edge to `depth` texels inside, from the
        // SDF's central differences one texel apart; light and view in the instance's frame.
        const std::string dp = fresh("bd"), gx = fresh("gx"), gy = fresh("gy"), x = fresh("bx"),
                          m = fresh("bm"), nx = fresh("nx"), ny = fresh("ny"), nl = fresh("nl");
        line("float " + dp + " = clamp(" + texels(n.width) + ", " + lit(min_bevel_texels()) + ", " +
             spread_limit(max_bevel_texels) + ");");
        line(T() + " " + gx + " = (" + sh_.sample("u + 1.0f / (float)size", "v") + " - " +
             sh_.sample("u - 1.0f / (float)size", "v") + ") * spread;");
        line(T() + " " + gy + " = (" + sh_.sample("u", "v + 1.0f / (float)size") + " - " +
             sh_.sample("u", "v - 1.0f / (float)size") + ") * spread;");
        line(T() + " " + x + " = clamp(d / " + dp + ", 0.0f, 1.0f);");
        line(T() + " " + m + " = 6.0f * " + x + " * (1.0f - " + x + ") / " + dp + ";");
        line(T() + " " + nx + " = -" + m + " * " + gx + ", " + ny + " = -" + m + " * " + gy + ";");
        line(T() + " " + nl + " = rsqrt(" + nx + " * " + nx + " + " + ny + " * " + ny +
             " + 1.0f);");
        // Diffuse relative to a flat face's, so flat parts keep their colour.
        const BevelLight bl = bevel_light(n);
        const double *L = bl.L, *H = bl.H, flat = bl.flat;
        const std::string dif = fresh("dif"), sp = fresh("sp"), sh = fresh("shd");
        line(T() + " " + dif + " = fmax((" + num(L[0]) + " * " + nx + " + " + num(L[1]) + " * " +
             ny + " + " + num(L[2]) + ") * " + nl + ", 0.0f) * " + num(1.0 / flat) + ";");
        line(T() + " " + sp + " = pow(fmax((" + num(H[0]) + " * " + nx + " + " + num(H[1]) + " * " +
             ny + " + " + num(H[2]) + ") * " + nl + ", 0.0f), (" + T() + ")" + lit(n.shininess) +
             ") * " + num(n.specular) + ";");
        line(T() + " " + sh + " = " + num(n.ambient) + " + " + num(1.0 - n.ambient) + " * " + dif +
             ";");
        line("cr = clamp(cr * " + sh + " + " + sp + ", 0.0f, 1.0f);");
        line("cg = clamp(cg * " + sh + " + " + sp + ", 0.0f, 1.0f);");
        line("cb = clamp(cb * " + sh + " + " + sp + ", 0.0f, 1.0f);");
    }

    void layer(const StyleGraph& g, const StyleLayer& L, std::size_t index) {
        out += "    { // layer " + std::to_string(index + 1) + "\n";
        line(T() + " cr = col.x, cg = col.y, cb = col.z, ca = col.w;");
        line(T() + " cov;");
        bool first = true, any_band = false;
        for (const StyleNode& n : L.nodes)
            any_band = any_band || is_band(n.kind);
        if (!any_band) {
            line("cov = fo;");
            first = false;
        }
        for (const StyleNode& n : L.nodes) {
            if (is_fill_source(n.kind))
                source(g, n);
            else if (is_band(n.kind))
                band(n, first);
            else if (n.kind == NodeKind::EdgeRamp)
                edge_ramp(n);
            else if (n.kind == NodeKind::Bevel)
                bevel(n);
        }
        if (sh_.span) line("cov = select((float16)(0.0f), cov, inside);");
        line(T() + " a_ = ca * cov" + (L.opacity == 1 ? std::string() : " * " + num(L.opacity)) +
             ";");
        const char* ch[3] = {"r", "g", "b"};
        if (L.blend == BlendMode::Over) {
            // As the plain path: the product first, then "over".
            for (const char* c : ch) {
                line(T() + " s" + c + "_ = c" + c + " * a_;");
                line(std::string("A") + c + " = s" + c + "_ + (1.0f - a_) * A" + c + ";");
            }
        } else {
            // Separable blending (W3C compositing): a_ (1 - ab) C + (1 - a_) A + a_ ab B(Cb, C),
            // with ab B written from the premultiplied backdrop A.
            line(T() + " ob_ = Aa;");
            for (const char* c : ch) {
                std::string ab_b;
                const std::string A = std::string("A") + c, C = std::string("c") + c;
                if (L.blend == BlendMode::Multiply)
                    ab_b = A + " * " + C;
                else if (L.blend == BlendMode::Screen)
                    ab_b = A + " + ob_ * " + C + " - " + A + " * " + C;
                else
                    ab_b = "fmin(ob_, " + A + " + ob_ * " + C + ")";
                line(A + " = a_ * " + C + " * (1.0f - ob_) + (1.0f - a_) * " + A + " + a_ * (" +
                     ab_b + ");");
            }
        }
        line("Aa = a_ + (1.0f - a_) * Aa;");
        out += "    }\n";
    }
};

std::vector<std::vector<std::size_t>> image_offsets(const std::vector<StyleGraph>& styles) {
    std::vector<std::vector<std::size_t>> off(styles.size());
    std::size_t at = 0;
    for (std::size_t s = 0; s < styles.size(); ++s)
        for (const StyleImage& im : styles[s].images) {
            off[s].push_back(at);
            at += im.rgba.size();
        }
    return off;
}

// The SDF samples in generated code: each shape's sampler, as Shape::sample writes it.
std::size_t count_samples(const std::string& code) {
    std::size_t n = 0;
    for (const char* name : {"noc_span_sample(", "noc_pool_sample("})
        for (std::size_t at = code.find(name); at != std::string::npos;
             at = code.find(name, at + 1))
            ++n;
    return n;
}

const Shape kPixel{"float", "int", "uint", "1", false};
const Shape kSpan{"float16", "int16", "uint16", "16", true};

void check(const std::vector<StyleGraph>& styles) {
    if (styles.empty() || styles.size() > 256)
        throw Error(ErrorKind::InvalidArgument, "styles: a scene takes 1 to 256 style graphs");
    check_style_code_size(styles, styles.size() == 1 && !styles[0].name.empty()
                                      ? styles[0].name
                                      : "the " + std::to_string(styles.size()) + " style graphs");
    std::size_t bytes = 0;
    for (const StyleGraph& g : styles) {
        g.validate();
        for (const StyleImage& im : g.images)
            bytes += im.rgba.size() * sizeof(float);
    }
    if (bytes > kMaxStyleDataBytes)
        throw Error(ErrorKind::InvalidArgument,
                    "styles: the graphs' images hold more than 256 MiB of texels");
}

std::size_t image_floats(const std::vector<StyleGraph>& styles) {
    std::size_t n = 0;
    for (const StyleGraph& g : styles)
        for (const StyleImage& im : g.images)
            n += im.rgba.size();
    return n;
}

// Each graph's numbers, in the order its writer reads them (the same in both shapes; the margin
// is a literal, not one of them).
std::vector<std::vector<float>> graph_values(const std::vector<StyleGraph>& styles) {
    const auto offsets = image_offsets(styles);
    std::vector<std::vector<float>> values(styles.size());
    for (std::size_t s = 0; s < styles.size(); ++s) {
        Writer w(kPixel, offsets[s], 0, 0, &values[s]);
        w.graph(styles[s]);
    }
    return values;
}

std::string shape_function(const std::vector<StyleGraph>& styles, const Shape& sh, double margin,
                           const std::vector<std::vector<float>>& values) {
    const auto offsets = image_offsets(styles);
    std::size_t values_at = image_floats(styles);
    std::string f;
    if (sh.span)
        f += "void noc_style_span(uint style, float16 sdf, float16 fo, float16 u, float16 v, "
             "float16 px, float py, int16 inside, float4 col, float kpx, float emt, "
             "__global const float* tex, uint size, float threshold, float spread, "
             "__global const float* sdata, float16* ar, float16* ag, float16* ab, float16* aa) {\n"
             "    float16 Ar = 0.0f, Ag = 0.0f, Ab = 0.0f, Aa = 0.0f;\n"
             "    float16 d = (sdf - threshold) * 2.0f * spread;\n";
    else
        f += "float4 noc_style_pixel(uint style, float sdf, float fo, float u, float v, float px, "
             "float py, float4 col, float kpx, float emt, NOC_POOL_ARG, uint word, uint size, "
             "float threshold, float spread, __global const float* sdata) {\n"
             "    float Ar = 0.0f, Ag = 0.0f, Ab = 0.0f, Aa = 0.0f;\n"
             "    float d = (sdf - threshold) * 2.0f * spread;\n";
    f += "    switch (style) {\n";
    for (std::size_t s = 0; s < styles.size(); ++s) {
        Writer w(sh, offsets[s], margin, values_at);
        w.graph(styles[s]);
        if (w.values_read() != values[s].size())
            throw Error(ErrorKind::InvalidArgument,
                        "styles: the generated code reads " + std::to_string(w.values_read()) +
                            " numbers of a graph that has " + std::to_string(values[s].size()));
        values_at += values[s].size();
        f +=
            s + 1 == styles.size() ? "    default: {\n" : "    case " + std::to_string(s) + ": {\n";
        f += w.out;
        f += "        break;\n    }\n";
    }
    f += "    }\n";
    if (sh.span)
        f += "    *ar = Ar;\n    *ag = Ag;\n    *ab = Ab;\n    *aa = Aa;\n}\n";
    else
        f += "    return (float4)(Ar, Ag, Ab, Aa);\n}\n";
    return f;
}

} // namespace

std::size_t StyleCodeSize::cost() const {
    return bytes + samples * kStyleSampleBytes;
}

namespace {

// Graph by graph, stopping once past the bound (a set too large is never generated whole).
StyleCodeSize code_size(const std::vector<const StyleGraph*>& styles, double margin) {
    std::vector<std::size_t> offsets; // the image offsets are literals: their digits count
    std::size_t at = 0;
    StyleCodeSize size;
    for (std::size_t s = 0; s < styles.size() && size.cost() <= kMaxStyleCodeCost; ++s) {
        styles[s]->validate(); // the writer relies on a valid graph
        offsets.clear();
        for (const StyleImage& im : styles[s]->images) {
            offsets.push_back(at);
            at += im.rgba.size();
        }
        for (const Shape* sh : {&kPixel, &kSpan}) {
            Writer w(*sh, offsets, margin);
            w.graph(*styles[s]);
            size.bytes += w.out.size();
            size.samples += count_samples(w.out);
        }
    }
    return size;
}

void check_code_size(const std::vector<const StyleGraph*>& styles, const std::string& what) {
    const StyleCodeSize size = code_size(styles, 0);
    if (size.cost() <= kMaxStyleCodeCost) return;
    auto mib = [](std::size_t b) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f MiB", double(b) / double(1 << 20));
        return std::string(text);
    };
    throw Error(ErrorKind::InvalidArgument,
                what +
                    ": the shading code generated for it is too large to build in reasonable "
                    "time (" +
                    (size.samples ? std::to_string(size.samples) + " SDF samples and " : "") +
                    mib(size.bytes) + " of code" + (styles.size() > 1 ? " so far" : "") +
                    "; at most " + mib(kMaxStyleCodeCost) + ", a sample counting " +
                    std::to_string(kStyleSampleBytes >> 10) +
                    " KiB: a bevel takes 8 samples, a drop or inner shadow 2): use fewer layers "
                    "or nodes");
}

std::vector<const StyleGraph*> pointers(const std::vector<StyleGraph>& styles) {
    std::vector<const StyleGraph*> p;
    for (const StyleGraph& g : styles)
        p.push_back(&g);
    return p;
}

} // namespace

StyleCodeSize style_code_size(const std::vector<StyleGraph>& styles, double margin) {
    return code_size(pointers(styles), margin);
}

void check_style_code_size(const std::vector<StyleGraph>& styles, const std::string& what) {
    check_code_size(pointers(styles), what);
}

void check_style_code_size(const StyleGraph& style, const std::string& what) {
    check_code_size({&style}, what);
}

std::string style_program_source(const std::vector<StyleGraph>& styles, double margin) {
    check(styles);
    if (!(margin >= 0 && margin <= 64))
        throw Error(ErrorKind::InvalidArgument, "styles: the textures' margin is out of range");
    const Shape& pixel = kPixel;
    const Shape& span = kSpan;
    std::string src = "// Generated from " + std::to_string(styles.size()) +
                      " style graph(s) by noc/style/style_codegen.cpp.\n";
    src += instantiate(kHelpers, pixel);
    src += instantiate(kHelpers, span);
    std::string image_helpers = kImageHelpers;
    replace_all(image_helpers, "$M", lit(max_image_coord()));
    src += image_helpers;
    const auto values = graph_values(styles);
    src += shape_function(styles, pixel, margin, values);
    src += "#if !NOC_POOL_IMAGE && !NOC_FRAME_IMAGE\n";
    src += shape_function(styles, span, margin, values);
    src += "#endif\n";
    return src;
}

std::vector<float> style_program_data(const std::vector<StyleGraph>& styles) {
    check(styles);
    std::vector<float> data;
    for (const StyleGraph& g : styles)
        for (const StyleImage& im : g.images)
            data.insert(data.end(), im.rgba.begin(), im.rgba.end());
    for (const std::vector<float>& v : graph_values(styles))
        data.insert(data.end(), v.begin(), v.end());
    if (data.empty()) data.push_back(0);
    return data;
}

} // namespace noc

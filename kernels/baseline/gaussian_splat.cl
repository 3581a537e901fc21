// The 2D Gaussian-splatting baseline (src/noc/baseline/README.md): every glyph's splats binned
// to screen tiles, each pixel blending its tile's list, and the backward pass gathered per
// splat over the pixels of its box, so no float atomics are needed and every sum runs in a
// fixed order. Glyph g's splats, lists and pixels are its own: a glyph renders and trains the
// same whichever glyphs share the launch. The formulas are those of the twin,
// src/noc/baseline/gaussian_reference.cpp.
//
// Build defines (GaussianConfig::to_defines()): NOC_GS_PARAMS (floats per splat: mean x, y,
// log scale x, y, angle, opacity logit), NOC_GS_CUTOFF (support radius in sigma),
// NOC_GS_ALPHA_MAX. Needs model/smooth_l1.cl.
//
// A prepared splat: geo0 = (mean x, mean y, cos, sin), geo1 = (1/sx², 1/sy², opacity, unused),
// box = its pixel box (x0, y0, x1, y1), empty when x1 < x0.

#define NOC_GS_CUT2 (NOC_GS_CUTOFF * NOC_GS_CUTOFF)
#define NOC_GS_EC exp(-0.5f * NOC_GS_CUT2)

// Splat (g0, g1) at point (px, py): alpha, and what the backward pass needs of it.
__attribute__((always_inline)) float noc_gs_alpha(float4 g0, float4 g1, float px, float py,
                                                  float* u, float* v, float* e, int* open) {
    float dx = px - g0.x, dy = py - g0.y;
    *u = g0.z * dx + g0.w * dy;
    *v = -g0.w * dx + g0.z * dy;
    float q = *u * *u * g1.x + *v * *v * g1.y;
    *e = 0.0f;
    *open = 0;
    if (!(q < NOC_GS_CUT2)) return 0.0f;
    *e = exp(-0.5f * q);
    float a = g1.z * (*e - NOC_GS_EC) / (1.0f - NOC_GS_EC);
    *open = a <= NOC_GS_ALPHA_MAX;
    return fmin(a, NOC_GS_ALPHA_MAX);
}

__attribute__((always_inline)) float noc_gs_pixel_x(int x, float kx) {
    return ((float)x + 0.5f) / kx;
}
__attribute__((always_inline)) float noc_gs_pixel_y(int y, float ky, float size) {
    return size - ((float)y + 0.5f) / ky;
}

// One work-item per (splat, glyph): the derived form and pixel box of every splat.
__kernel void gaussian_prepare(__global const float* P, uint count, float size, uint width,
                               uint height, float lmin, float lmax, __global float4* geo0,
                               __global float4* geo1, __global int4* box) {
    uint i = get_global_id(0), g = get_global_id(1);
    if (i >= count) return;
    size_t at = (size_t)g * count + i;
    __global const float* p = P + at * NOC_GS_PARAMS;
    float lx = clamp(p[2], lmin, lmax), ly = clamp(p[3], lmin, lmax);
    float c = cos(p[4]), s = sin(p[4]);
    float sx = exp(lx), sy = exp(ly);
    geo0[at] = (float4)(p[0], p[1], c, s);
    geo1[at] = (float4)(exp(-2.0f * lx), exp(-2.0f * ly), 1.0f / (1.0f + exp(-p[5])), 0.0f);
    float ex = NOC_GS_CUTOFF * hypot(sx * c, sy * s), ey = NOC_GS_CUTOFF * hypot(sx * s, sy * c);
    float kx = (float)width / size, ky = (float)height / size;
    // Pixel centres within the box, a hair wider (the cut-off test decides); a NaN anywhere
    // leaves the box empty.
    float fx0 = (p[0] - ex) * kx - 0.501f, fx1 = (p[0] + ex) * kx - 0.499f;
    float fy0 = (size - p[1] - ey) * ky - 0.501f, fy1 = (size - p[1] + ey) * ky - 0.499f;
    int4 b = (int4)(0, 0, -1, -1);
    if (fx0 <= fx1 && fy0 <= fy1 && fx1 >= 0.0f && fy1 >= 0.0f && fx0 <= (float)width &&
        fy0 <= (float)height)
        b = (int4)(max((int)ceil(fx0), 0), max((int)ceil(fy0), 0),
                   min((int)floor(fx1), (int)width - 1), min((int)floor(fy1), (int)height - 1));
    box[at] = b;
}

__attribute__((always_inline)) int noc_gs_in_tile(int4 b, int x0, int y0, int tile) {
    return b.x <= b.z && b.y <= b.w && b.x < x0 + tile && b.z >= x0 && b.y < y0 + tile && b.w >= y0;
}

// One work-item per (tile, glyph): how many of the glyph's splats touch the tile.
__kernel void gaussian_bin_count(__global const int4* box, uint count, uint tile, uint tiles_x,
                                 uint tiles, __global uint* counts) {
    uint t = get_global_id(0), g = get_global_id(1);
    if (t >= tiles) return;
    int x0 = (int)((t % tiles_x) * tile), y0 = (int)((t / tiles_x) * tile);
    __global const int4* b = box + (size_t)g * count;
    uint n = 0;
    for (uint i = 0; i < count; ++i)
        n += noc_gs_in_tile(b[i], x0, y0, (int)tile);
    counts[(size_t)g * tiles + t] = n;
}

// One work-item per glyph: where each tile's list starts in the glyph's part of the list
// buffer (`capacity` entries, which the host sizes to hold every list; clamped regardless).
__kernel void gaussian_bin_scan(__global const uint* counts, uint tiles, uint glyphs, uint capacity,
                                __global uint* offsets) {
    uint g = get_global_id(0);
    if (g >= glyphs) return;
    __global const uint* c = counts + (size_t)g * tiles;
    __global uint* o = offsets + (size_t)g * (tiles + 1);
    uint s = 0;
    for (uint t = 0; t < tiles; ++t) {
        o[t] = s;
        s = min(s + c[t], capacity);
    }
    o[tiles] = s;
}

// One work-item per (tile, glyph): the tile's list, splats in index order.
__kernel void gaussian_bin_fill(__global const int4* box, uint count, uint tile, uint tiles_x,
                                uint tiles, uint capacity, __global const uint* offsets,
                                __global uint* list) {
    uint t = get_global_id(0), g = get_global_id(1);
    if (t >= tiles) return;
    int x0 = (int)((t % tiles_x) * tile), y0 = (int)((t / tiles_x) * tile);
    __global const int4* b = box + (size_t)g * count;
    __global const uint* o = offsets + (size_t)g * (tiles + 1);
    __global uint* l = list + (size_t)g * capacity;
    uint at = o[t], end = o[t + 1];
    for (uint i = 0; i < count && at < end; ++i)
        if (noc_gs_in_tile(b[i], x0, y0, (int)tile)) l[at++] = i;
}

// One work-item per (pixel, glyph). mode 0: out = the pixel's opacity. mode 1 (training):
// against target, out = d loss / d O * T (what the backward pass needs of the pixel: dO/dalpha_i
// = T / (1 - alpha_i)) and loss = the pixel's share of the mean smooth L1.
// sf: the launch's scalars (kernel_contract.h, NocSplatForward).
__kernel void gaussian_forward(__global const uint* list, __global const uint* offsets,
                               __global const float4* geo0, __global const float4* geo1,
                               __global const int4* box, const NocSplatForward sf,
                               __global const float* target, __global float* out,
                               __global float* loss) {
    const uint count = sf.count, width = sf.width, height = sf.height, tile = sf.tile;
    const uint tiles_x = sf.tiles_x, tiles = sf.tiles, capacity = sf.capacity, mode = sf.mode;
    const float size = sf.size, beta = sf.beta;
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    uint g = get_global_id(2);
    if (x >= (int)width || y >= (int)height) return;
    float kx = (float)width / size, ky = (float)height / size;
    float px = noc_gs_pixel_x(x, kx), py = noc_gs_pixel_y(y, ky, size);
    uint t = (uint)(y / (int)tile) * tiles_x + (uint)(x / (int)tile);
    __global const uint* o = offsets + (size_t)g * (tiles + 1);
    __global const uint* l = list + (size_t)g * capacity;
    size_t base = (size_t)g * count;
    float T = 1.0f;
    for (uint k = o[t]; k < o[t + 1]; ++k) {
        size_t at = base + l[k];
        int4 b = box[at];
        if (x < b.x || x > b.z || y < b.y || y > b.w) continue;
        float u, v, e;
        int open;
        T *= 1.0f - noc_gs_alpha(geo0[at], geo1[at], px, py, &u, &v, &e, &open);
    }
    size_t pix = ((size_t)g * height + (size_t)y) * width + (size_t)x;
    if (mode == 0) {
        out[pix] = 1.0f - T;
        return;
    }
    float inv = 1.0f / ((float)width * (float)height), grad;
    loss[pix] = noc_smooth_l1(1.0f - T - target[pix], beta, &grad) * inv;
    out[pix] = grad * inv * T;
}

// One work-item per (splat, glyph): its parameters' gradient, gathered over its box in row
// order from the forward pass's dL/dO * T, written to G (layout of P; adam_flat_step with one
// chunk sums and zeroes it).
__kernel void gaussian_backward(__global const float* P, __global const float4* geo0,
                                __global const float4* geo1, __global const int4* box, uint count,
                                float size, uint width, uint height, float lmin, float lmax,
                                __global const float* dT, __global float* G) {
    uint i = get_global_id(0), g = get_global_id(1);
    if (i >= count) return;
    size_t at = (size_t)g * count + i;
    float4 g0 = geo0[at], g1 = geo1[at];
    int4 b = box[at];
    float kx = (float)width / size, ky = (float)height / size;
    const float denom = 1.0f - NOC_GS_EC;
    float d0 = 0, d1 = 0, d2 = 0, d3 = 0, d4 = 0, d5 = 0;
    __global const float* w = dT + (size_t)g * width * height;
    // The support's conic q = A dx² + 2 B dx dy + C dy²: each row visits only the pixels
    // between its crossings of q = cutoff² (one pixel wider each side for rounding), not the
    // whole box.
    float A = g0.z * g0.z * g1.x + g0.w * g0.w * g1.y, B = g0.z * g0.w * (g1.x - g1.y),
          C = g0.w * g0.w * g1.x + g0.z * g0.z * g1.y;
    for (int y = b.y; y <= b.w; ++y) {
        float py = noc_gs_pixel_y(y, ky, size), dy = py - g0.y;
        float disc = B * B * dy * dy - A * (C * dy * dy - NOC_GS_CUT2);
        if (!(disc >= 0.0f)) continue;
        float r = sqrt(disc), mid = g0.x - B * dy / A;
        int xa = max(b.x, (int)ceil((mid - r / A) * kx - 0.5f) - 1);
        int xb = min(b.z, (int)floor((mid + r / A) * kx - 0.5f) + 1);
        for (int x = xa; x <= xb; ++x) {
            float u, v, e;
            int open;
            float a = noc_gs_alpha(g0, g1, noc_gs_pixel_x(x, kx), py, &u, &v, &e, &open);
            if (!(a > 0.0f) || !open) continue;
            float da = w[(size_t)y * width + (size_t)x] / (1.0f - a);
            float dq = da * g1.z * (-0.5f * e / denom);
            float du = 2.0f * u * g1.x * dq, dv = 2.0f * v * g1.y * dq;
            d0 += -g0.z * du + g0.w * dv;
            d1 += -g0.w * du - g0.z * dv;
            d2 -= u * du;
            d3 -= v * dv;
            d4 += v * du - u * dv;
            d5 += da * (e - NOC_GS_EC) / denom;
        }
    }
    __global const float* p = P + at * NOC_GS_PARAMS;
    __global float* o = G + at * NOC_GS_PARAMS;
    o[0] = d0;
    o[1] = d1;
    o[2] = p[2] >= lmin && p[2] <= lmax ? d2 : 0.0f;
    o[3] = p[3] >= lmin && p[3] <= lmax ? d3 : 0.0f;
    o[4] = d4;
    o[5] = d5 * g1.z * (1.0f - g1.z);
}

// After adam_flat_step: log scales into [lmin, lmax], means into [-size, 2 size] (twin:
// ref_gaussian_project).
__kernel void gaussian_project(__global float* P, uint n, float size, float lmin, float lmax) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uint j = i % NOC_GS_PARAMS;
    if (j < 2)
        P[i] = clamp(P[i], -size, 2.0f * size);
    else if (j < 4)
        P[i] = clamp(P[i], lmin, lmax);
}

// One work-item per glyph: its loss, the pixels' shares summed in order.
__kernel void gaussian_loss_sum(__global const float* loss, uint pixels, uint glyphs,
                                __global float* out) {
    uint g = get_global_id(0);
    if (g >= glyphs) return;
    __global const float* l = loss + (size_t)g * pixels;
    float s = 0.0f;
    for (uint k = 0; k < pixels; ++k)
        s += l[k];
    out[g] = s;
}

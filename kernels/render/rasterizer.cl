// Tiled compute rasterizer for glyph instances (docs/design.md, "Real-time renderer"): instances
// are binned into screen tiles with a per-tile count and prefix sum, each tile's list is put in
// depth order, and every pixel composites the instances of its tile far to near ("over",
// premultiplied), so the result is that of a depth-tested, blended draw and independent of binning
// order.
//
// Instance i: geo0 = (centre x, centre y, half side in pixels, depth), geo1 = (cos, sin,
// unused, unused) of its rotation, colour = straight RGBA in [0, 1], slot = its texture's page
// (among the frame's page arguments) and slot. Texture row 0 is the glyph's top; screen y points
// down.
//
// Build options: NOC_POOL_IMAGE (1: pool pages are image2d_array_t; 0: float buffers),
// NOC_FRAME_IMAGE (1: write_only image2d_t frame; 0: packed RGBA8 uint buffer). Tile and span
// sizes come from the host/kernel contract. Twin: src/noc/render/scene_reference.cpp.

__attribute__((always_inline)) int4 noc_instance_tiles(float4 g0, float4 g1, uint tiles_x,
                                                       uint tiles_y) {
    float e = g0.z * (fabs(g1.x) + fabs(g1.y)); // half extent of the rotated square
    float x0 = g0.x - e, x1 = g0.x + e, y0 = g0.y - e, y1 = g0.y + e;
    int tx0 = max((int)floor(x0 / NOC_RASTER_TILE), 0),
        ty0 = max((int)floor(y0 / NOC_RASTER_TILE), 0);
    int tx1 = min((int)floor(x1 / NOC_RASTER_TILE), (int)tiles_x - 1);
    int ty1 = min((int)floor(y1 / NOC_RASTER_TILE), (int)tiles_y - 1);
    return (int4)(tx0, ty0, tx1, ty1); // empty when tx1 < tx0 or ty1 < ty0 (off screen)
}

__kernel void bin_count(__global const float4* geo0, __global const float4* geo1, uint n,
                        uint tiles_x, uint tiles_y, volatile __global uint* tile_counts) {
    uint i = get_global_id(0);
    if (i >= n) return;
    int4 t = noc_instance_tiles(geo0[i], geo1[i], tiles_x, tiles_y);
    for (int y = t.y; y <= t.w; ++y)
        for (int x = t.x; x <= t.z; ++x)
            atomic_inc(&tile_counts[y * tiles_x + x]);
}

// Exclusive prefix sum of the tile counts (a few thousand tiles: one work-item is enough);
// offsets[tiles] receives the total.
__kernel void scan_tiles(__global const uint* counts, uint tiles, __global uint* offsets) {
    if (get_global_id(0) != 0) return;
    uint s = 0;
    for (uint t = 0; t < tiles; ++t) {
        offsets[t] = s;
        s += counts[t];
    }
    offsets[tiles] = s;
}

__kernel void bin_scatter(__global const float4* geo0, __global const float4* geo1, uint n,
                          uint tiles_x, uint tiles_y, __global const uint* offsets,
                          volatile __global uint* fill, __global uint* list) {
    uint i = get_global_id(0);
    if (i >= n) return;
    int4 t = noc_instance_tiles(geo0[i], geo1[i], tiles_x, tiles_y);
    for (int y = t.y; y <= t.w; ++y)
        for (int x = t.x; x <= t.z; ++x) {
            uint tile = y * tiles_x + x;
            list[offsets[tile] + atomic_inc(&fill[tile])] = i;
        }
}

// Far first (larger depth), then by instance index: a strict order, so the sorted list does
// not depend on the order the atomics placed it in.
__attribute__((always_inline)) int noc_before(__global const float4* geo0, uint a, uint b) {
    float da = geo0[a].w, db = geo0[b].w;
    return da > db || (da == db && a < b);
}

// One work-item per tile: shell sort of its list into compositing order.
__kernel void sort_tiles(__global const float4* geo0, __global const uint* offsets, uint tiles,
                         __global uint* list) {
    uint t = get_global_id(0);
    if (t >= tiles) return;
    uint begin = offsets[t], n = offsets[t + 1] - begin;
    __global uint* l = list + begin;
    for (uint gap = n / 2; gap > 0; gap /= 2)
        for (uint i = gap; i < n; ++i) {
            uint v = l[i];
            uint j = i;
            while (j >= gap && noc_before(geo0, v, l[j - gap])) {
                l[j] = l[j - gap];
                j -= gap;
            }
            l[j] = v;
        }
}

// The pool pages a frame samples are NOC_FRAME_PAGES arguments (unused ones repeat page 0); an
// instance's texture word names its page among them and its slot (kernel_contract.h).
#define NOC_POOL_PASS pool0, pool1, pool2, pool3, pool4, pool5, pool6, pool7
#if NOC_FRAME_PAGES != 8
#error "the rasterizer's page arguments are written for 8 pages"
#endif
#if NOC_POOL_IMAGE
#define NOC_PAGE_TYPE read_only image2d_array_t
#define NOC_POOL_ARG                                                                               \
    NOC_PAGE_TYPE pool0, NOC_PAGE_TYPE pool1, NOC_PAGE_TYPE pool2, NOC_PAGE_TYPE pool3,            \
        NOC_PAGE_TYPE pool4, NOC_PAGE_TYPE pool5, NOC_PAGE_TYPE pool6, NOC_PAGE_TYPE pool7
__constant sampler_t noc_raster_sampler =
    CLK_NORMALIZED_COORDS_FALSE | CLK_ADDRESS_CLAMP_TO_EDGE | CLK_FILTER_LINEAR;
// Images cannot be chosen by value in OpenCL C: one branch per page argument.
__attribute__((always_inline)) float noc_pool_sample(NOC_POOL_ARG, uint word, uint size, float u,
                                                     float v) {
    float4 c = (float4)(u * (float)size, v * (float)size,
                        (float)(word & ((1u << NOC_FRAME_PAGE_SHIFT) - 1u)), 0.0f);
    switch (word >> NOC_FRAME_PAGE_SHIFT) {
    case 0:
        return read_imagef(pool0, noc_raster_sampler, c).x;
    case 1:
        return read_imagef(pool1, noc_raster_sampler, c).x;
    case 2:
        return read_imagef(pool2, noc_raster_sampler, c).x;
    case 3:
        return read_imagef(pool3, noc_raster_sampler, c).x;
    case 4:
        return read_imagef(pool4, noc_raster_sampler, c).x;
    case 5:
        return read_imagef(pool5, noc_raster_sampler, c).x;
    case 6:
        return read_imagef(pool6, noc_raster_sampler, c).x;
    default:
        return read_imagef(pool7, noc_raster_sampler, c).x;
    }
}
#else
#define NOC_PAGE_TYPE __global const float*
#define NOC_POOL_ARG                                                                               \
    NOC_PAGE_TYPE pool0, NOC_PAGE_TYPE pool1, NOC_PAGE_TYPE pool2, NOC_PAGE_TYPE pool3,            \
        NOC_PAGE_TYPE pool4, NOC_PAGE_TYPE pool5, NOC_PAGE_TYPE pool6, NOC_PAGE_TYPE pool7
// The texture a word names: its page's base plus its slot.
__attribute__((always_inline)) __global const float* noc_pool_texture(NOC_POOL_ARG, uint word,
                                                                      uint size) {
    uint p = word >> NOC_FRAME_PAGE_SHIFT;
    __global const float* page = p == 0   ? pool0
                                 : p == 1 ? pool1
                                 : p == 2 ? pool2
                                 : p == 3 ? pool3
                                 : p == 4 ? pool4
                                 : p == 5 ? pool5
                                 : p == 6 ? pool6
                                          : pool7;
    return page + (size_t)(word & ((1u << NOC_FRAME_PAGE_SHIFT) - 1u)) * size * size;
}
__attribute__((always_inline)) float noc_pool_sample(NOC_POOL_ARG, uint word, uint size, float u,
                                                     float v) {
    return noc_sample_buffer(noc_pool_texture(NOC_POOL_PASS, word, size), (int)size, u, v);
}
#endif

#if NOC_FRAME_IMAGE
#define NOC_FRAME_ARG write_only image2d_t frame
#else
#define NOC_FRAME_ARG __global uint* frame
#endif

// Procedural effects (EffectStyle), drawn when built with NOC_EFFECTS=1 (a separate program,
// so frames without effects run the plain loop); `fx` holds the scene's NocEffectParams.
// Style graphs, drawn when built with NOC_STYLED=1: the program then ends with the graphs'
// generated code (src/noc/style/style_codegen.cpp), which defines the two functions declared
// here, and `fx` is the data buffer that code reads (the graphs' images). geo1.z holds an
// instance's style, geo1.w its texels per em.
#ifndef NOC_EFFECTS
#define NOC_EFFECTS 0
#endif
#ifndef NOC_STYLED
#define NOC_STYLED 0
#endif
#if NOC_STYLED
#define NOC_FX_ARG __global const float* fx
float4 noc_style_pixel(uint style, float sdf, float fo, float u, float v, float px, float py,
                       float4 col, float kpx, float emt, NOC_POOL_ARG, uint word, uint size,
                       float threshold, float spread, __global const float* sdata);
#if !NOC_POOL_IMAGE && !NOC_FRAME_IMAGE
void noc_style_span(uint style, float16 sdf, float16 fo, float16 u, float16 v, float16 px, float py,
                    int16 inside, float4 col, float kpx, float emt, __global const float* tex,
                    uint size, float threshold, float spread, __global const float* sdata,
                    float16* ar, float16* ag, float16* ab, float16* aa);
#endif
#else
#define NOC_FX_ARG __constant NocEffectParams* fx
#endif

// The effect sizes of an instance drawn at kpx pixels per texel, in its texels, clamped to what
// its SDF of spread r holds (r less the contract's insets: outline r - 1, glow r - 1/2, ramp
// r - 1; offsets the default 4-texel margin): (outline width, glow radius, shadow dx, dy);
// *ramp = shadow edge ramp.
__attribute__((always_inline)) float4 noc_fx_texels(__constant NocEffectParams* fx, float kpx,
                                                    float spread, float* ramp) {
    float4 t =
        (float4)(fx->outline_width, fx->glow_radius, fx->shadow_offset[0], fx->shadow_offset[1]) /
        kpx;
    *ramp = fmax(fmin(fx->shadow_softness / kpx, spread - NOC_FX_SOFTNESS_INSET), 1.0f / kpx);
    return (float4)(fmin(t.x, spread - NOC_FX_OUTLINE_INSET), fmin(t.y, spread - NOC_FX_GLOW_INSET),
                    clamp(t.z, -NOC_FX_MAX_SHADOW_OFFSET, NOC_FX_MAX_SHADOW_OFFSET),
                    clamp(t.w, -NOC_FX_MAX_SHADOW_OFFSET, NOC_FX_MAX_SHADOW_OFFSET));
}

// Layer `col` (straight RGBA) at opacity o over the premultiplied acc.
__attribute__((always_inline)) float4 noc_over(float4 col, float o, float4 acc) {
    float a = col.w * o;
    return (float4)(col.xyz * a, a) + (1.0f - a) * acc;
}

// fr: the frame's scalars (kernel_contract.h, NocRasterFrame).
__kernel void shade(__global const uint* list, __global const uint* offsets,
                    __global const float4* geo0, __global const float4* geo1,
                    __global const float4* color, __global const uint* slot, NOC_POOL_ARG,
                    NOC_FX_ARG, const NocRasterFrame fr, NOC_FRAME_ARG) {
    const uint tiles_x = fr.tiles_x, size = fr.size, width = fr.width, height = fr.height;
    const float threshold = fr.threshold, spread = fr.spread;
    const float4 background =
        (float4)(fr.background[0], fr.background[1], fr.background[2], fr.background[3]);
    uint x = get_global_id(0), y = get_global_id(1);
    if (x >= width || y >= height) return;
    uint tile = (y / NOC_RASTER_TILE) * tiles_x + x / NOC_RASTER_TILE;
    float2 p = (float2)((float)x + 0.5f, (float)y + 0.5f);
    float4 c = background; // premultiplied
    for (uint k = offsets[tile]; k < offsets[tile + 1]; ++k) {
        uint i = list[k];
        float4 g0 = geo0[i], g1 = geo1[i];
        float2 d = p - g0.xy;
        // Rotate into the instance's frame; the texture spans [-half, half]^2 there.
        float lx = g1.x * d.x + g1.y * d.y, ly = -g1.y * d.x + g1.x * d.y;
        float u = lx / (2.0f * g0.z) + 0.5f, v = ly / (2.0f * g0.z) + 0.5f;
        if (u < 0.0f || u >= 1.0f || v < 0.0f || v >= 1.0f) continue;
        float sdf = noc_pool_sample(NOC_POOL_PASS, slot[i], size, u, v);
        float kpx = 2.0f * g0.z / (float)size; // on-screen pixels per texel
        float o = noc_opacity(sdf, threshold, spread, kpx);
        float4 col = color[i];
#if NOC_STYLED
        float4 acc = noc_style_pixel((uint)g1.z, sdf, o, u, v, p.x, p.y, col, kpx, g1.w,
                                     NOC_POOL_PASS, slot[i], size, threshold, spread, fx);
        c = acc + (1.0f - acc.w) * c;
#elif !NOC_EFFECTS
        float a = col.w * o;
        float4 src = (float4)(col.xyz * a, a);
        c = src + (1.0f - a) * c;
#else
        // The instance's layers back to front (shadow, glow, outline, fill), then over c.
        float4 acc = (float4)(0.0f);
        float dist = (sdf - threshold) * 2.0f * spread; // texels, positive inside
        float ramp;
        float4 ft = noc_fx_texels(fx, kpx, spread, &ramp);
        float4 shadow = vload4(0, fx->shadow_color);
        if (shadow.w > 0.0f) {
            float ss = noc_pool_sample(NOC_POOL_PASS, slot[i], size, u - ft.z / (float)size,
                                       v - ft.w / (float)size);
            acc = noc_over(shadow,
                           clamp((ss - threshold) * 2.0f * spread / ramp + 0.5f, 0.0f, 1.0f), acc);
        }
        if (ft.y > 0.0f) {
            float gl = clamp(1.0f + dist / ft.y, 0.0f, 1.0f);
            acc = noc_over(vload4(0, fx->glow_color), gl * gl, acc);
        }
        if (ft.x > 0.0f)
            acc = noc_over(vload4(0, fx->outline_color),
                           clamp((dist + ft.x) * kpx + 0.5f, 0.0f, 1.0f), acc);
        acc = noc_over(col, o, acc);
        c = acc + (1.0f - acc.w) * c;
#endif
    }
#if NOC_FRAME_IMAGE
    write_imagef(frame, (int2)((int)x, (int)y), c);
#else
    uint4 q = convert_uint4_sat_rte(clamp(c, 0.0f, 1.0f) * 255.0f);
    frame[y * width + x] = q.x | (q.y << 8) | (q.z << 16) | (q.w << 24);
#endif
}

#if !NOC_POOL_IMAGE && !NOC_FRAME_IMAGE
#if NOC_SPAN != 16
#error "the span shading shape is written for float16 spans"
#endif
// Bilinear of 16 lanes, texel centres, clamp to edge: indices in vector form, then 4 gathers a
// lane.
__attribute__((always_inline)) float16 noc_span_sample(__global const float* tex, uint size,
                                                       float16 u, float16 v) {
    float16 fx = u * (float)size - 0.5f, fy = v * (float)size - 0.5f;
    float16 fx0 = floor(fx), fy0 = floor(fy);
    float16 wx = fx - fx0, wy = fy - fy0;
    int16 ix0 = clamp(convert_int16(fx0), 0, (int)size - 1);
    int16 ix1 = clamp(convert_int16(fx0) + 1, 0, (int)size - 1);
    int16 iy0 = clamp(convert_int16(fy0), 0, (int)size - 1);
    int16 iy1 = clamp(convert_int16(fy0) + 1, 0, (int)size - 1);
    int a00[16], a10[16], a01[16], a11[16];
    vstore16(iy0 * (int)size + ix0, 0, a00);
    vstore16(iy0 * (int)size + ix1, 0, a10);
    vstore16(iy1 * (int)size + ix0, 0, a01);
    vstore16(iy1 * (int)size + ix1, 0, a11);
    float t00[16], t10[16], t01[16], t11[16];
    for (int l = 0; l < 16; ++l) {
        t00[l] = tex[a00[l]];
        t10[l] = tex[a10[l]];
        t01[l] = tex[a01[l]];
        t11[l] = tex[a11[l]];
    }
    return (1.0f - wy) * ((1.0f - wx) * vload16(0, t00) + wx * vload16(0, t10)) +
           wy * ((1.0f - wx) * vload16(0, t01) + wx * vload16(0, t11));
}

// Layer COL (straight float4) at opacities OP (float16) over the span accumulators ar..aa.
#define NOC_SPAN_OVER(COL, OP)                                                                     \
    {                                                                                              \
        float16 a_ = (COL).w * (OP);                                                               \
        ar = (COL).x * a_ + (1.0f - a_) * ar;                                                      \
        ag = (COL).y * a_ + (1.0f - a_) * ag;                                                      \
        ab = (COL).z * a_ + (1.0f - a_) * ab;                                                      \
        aa = a_ + (1.0f - a_) * aa;                                                                \
    }

// The CPU shape of `shade`: one work-item per span of 16 pixels of a row, the math vectorised
// across the span with float16 (PoCL does not vectorise loops across work-items), instances
// rejected per span by their bounding box before any vector work. Same arithmetic per pixel.
__kernel void shade_span(__global const uint* list, __global const uint* offsets,
                         __global const float4* geo0, __global const float4* geo1,
                         __global const float4* color, __global const uint* slot, NOC_POOL_ARG,
                         NOC_FX_ARG, const NocRasterFrame fr, NOC_FRAME_ARG) {
    const uint tiles_x = fr.tiles_x, size = fr.size, width = fr.width, height = fr.height;
    const float threshold = fr.threshold, spread = fr.spread;
    const float4 background =
        (float4)(fr.background[0], fr.background[1], fr.background[2], fr.background[3]);
    uint x0 = get_global_id(0) * NOC_SPAN, y = get_global_id(1);
    if (x0 >= width || y >= height) return;
    uint tile = (y / NOC_RASTER_TILE) * tiles_x + x0 / NOC_RASTER_TILE;
    const float16 lane = (float16)(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, 9.0f,
                                   10.0f, 11.0f, 12.0f, 13.0f, 14.0f, 15.0f);
    float16 px = (float)x0 + 0.5f + lane;
    float py = (float)y + 0.5f;
    float16 cr = (float16)(background.x), cg = (float16)(background.y),
            cb = (float16)(background.z), ca = (float16)(background.w);
    for (uint k = offsets[tile]; k < offsets[tile + 1]; ++k) {
        uint i = list[k];
        float4 g0 = geo0[i], g1 = geo1[i];
        float e = g0.z * (fabs(g1.x) + fabs(g1.y));
        if (py < g0.y - e || py > g0.y + e || (float)x0 + (float)NOC_SPAN < g0.x - e ||
            (float)x0 > g0.x + e)
            continue;
        float16 dx = px - g0.x;
        float dy = py - g0.y;
        float inv = 0.5f / g0.z; // (2 half)^-1: texture units per pixel
        float16 u = (g1.x * dx + g1.y * dy) * inv + 0.5f;
        float16 v = (-g1.y * dx + g1.x * dy) * inv + 0.5f;
        int16 inside = isgreaterequal(u, (float16)(0.0f)) & isless(u, (float16)(1.0f)) &
                       isgreaterequal(v, (float16)(0.0f)) & isless(v, (float16)(1.0f));
        if (!any(inside)) continue;
        __global const float* tex = noc_pool_texture(NOC_POOL_PASS, slot[i], size);
        float16 sdf = noc_span_sample(tex, size, u, v);
        float kpx = 2.0f * g0.z / (float)size;
        float16 o =
            clamp((sdf - threshold) * 2.0f * spread * noc_fill_k(kpx, spread) + 0.5f, 0.0f, 1.0f);
        o = select((float16)(0.0f), o, inside);
        float4 col = color[i];
#if NOC_STYLED
        float16 ar, ag, ab, aa;
        noc_style_span((uint)g1.z, sdf, o, u, v, px, py, inside, col, kpx, g1.w, tex, size,
                       threshold, spread, fx, &ar, &ag, &ab, &aa);
        cr = ar + (1.0f - aa) * cr;
        cg = ag + (1.0f - aa) * cg;
        cb = ab + (1.0f - aa) * cb;
        ca = aa + (1.0f - aa) * ca;
#elif !NOC_EFFECTS
        // The products first, as the styled path does (the same rounding).
        float16 a = col.w * o;
        float16 sr = col.x * a, sg = col.y * a, sb = col.z * a;
        cr = sr + (1.0f - a) * cr;
        cg = sg + (1.0f - a) * cg;
        cb = sb + (1.0f - a) * cb;
        ca = a + (1.0f - a) * ca;
#else
        // As in `shade`: shadow, glow, outline and fill over each other, then over the frame.
        float16 ar = (float16)(0.0f), ag = ar, ab = ar, aa = ar;
        float16 dist = (sdf - threshold) * 2.0f * spread;
        float ramp;
        float4 ft = noc_fx_texels(fx, kpx, spread, &ramp);
        float4 shadow = vload4(0, fx->shadow_color);
        if (shadow.w > 0.0f) {
            float16 ss = noc_span_sample(tex, size, u - ft.z / (float)size, v - ft.w / (float)size);
            float16 so = clamp((ss - threshold) * 2.0f * spread / ramp + 0.5f, 0.0f, 1.0f);
            NOC_SPAN_OVER(shadow, select((float16)(0.0f), so, inside));
        }
        if (ft.y > 0.0f) {
            float16 gl = clamp(1.0f + dist / ft.y, 0.0f, 1.0f);
            float4 glow = vload4(0, fx->glow_color);
            NOC_SPAN_OVER(glow, select((float16)(0.0f), gl * gl, inside));
        }
        if (ft.x > 0.0f) {
            float16 oo = clamp((dist + ft.x) * kpx + 0.5f, 0.0f, 1.0f);
            float4 outline = vload4(0, fx->outline_color);
            NOC_SPAN_OVER(outline, select((float16)(0.0f), oo, inside));
        }
        NOC_SPAN_OVER(col, o);
        cr = ar + (1.0f - aa) * cr;
        cg = ag + (1.0f - aa) * cg;
        cb = ab + (1.0f - aa) * cb;
        ca = aa + (1.0f - aa) * ca;
#endif
    }
    uint16 q = convert_uint16_sat_rte(clamp(cr, 0.0f, 1.0f) * 255.0f) |
               (convert_uint16_sat_rte(clamp(cg, 0.0f, 1.0f) * 255.0f) << 8) |
               (convert_uint16_sat_rte(clamp(cb, 0.0f, 1.0f) * 255.0f) << 16) |
               (convert_uint16_sat_rte(clamp(ca, 0.0f, 1.0f) * 255.0f) << 24);
    if (x0 + NOC_SPAN <= width) {
        vstore16(q, 0, frame + y * width + x0);
    } else {
        uint qs[16];
        vstore16(q, 0, qs);
        for (uint l = 0; x0 + l < width; ++l)
            frame[y * width + x0 + l] = qs[l];
    }
}
#endif

// The rasterizer's backward pass (docs/design.md, "Edit feedback"): from a smooth L1 loss between
// a scene's frame and a target frame to d(loss)/d(texel) of the scene's textures, through each
// pixel's premultiplied "over" of its instances, their effect layers, the opacity clamps and the
// bilinear samples. Deterministic without atomics: every pixel writes its own cells of its
// instances' gradient windows, every instance scatters its window into its own texel gradient in
// row order, and every texel sums its texture's instances in index order. Requires
// model/smooth_l1.cl, render/render_path.cl and render/rasterizer.cl (pool pages, binning,
// effects) before it. Twin:
// src/noc/render/scene_backward_reference.cpp.
//
// Instance i's window win[i] (NocGradWindow): the pixels of its bounding box on the frame and its
// first cell in `cells`; a cell holds d(loss)/d(sdf) of the instance's two samples at that pixel:
// (at the pixel's point, at the shadow's point). bins: the scene's tile lists as one buffer, the
// tiles' offsets (tiles + 1 of them) and then the instances they index.

// Layers of one instance at one pixel, back to front, as `shade` draws them: colour, opacity and
// the opacity's derivative with respect to the main and the shadow sample (0 where a clamp
// saturates).
typedef struct {
    int n;
    float4 col[4];
    float op[4], dm[4], ds[4];
    float u, v, su, sv;
} NocLayers;

__attribute__((always_inline)) float noc_clamp01(float x, float slope, float* d) {
    *d = x > 0.0f && x < 1.0f ? slope : 0.0f;
    return clamp(x, 0.0f, 1.0f);
}

// 0 when pixel centre p lies outside the instance's square.
__attribute__((always_inline)) int noc_layers(NOC_POOL_ARG, uint word, uint size, float threshold,
                                              float spread, __constant NocEffectParams* fx,
                                              float4 g0, float4 g1, float4 col, float2 p,
                                              NocLayers* L) {
    float2 d = p - g0.xy;
    float lx = g1.x * d.x + g1.y * d.y, ly = -g1.y * d.x + g1.x * d.y;
    float u = lx / (2.0f * g0.z) + 0.5f, v = ly / (2.0f * g0.z) + 0.5f;
    if (u < 0.0f || u >= 1.0f || v < 0.0f || v >= 1.0f) return 0;
    L->u = u;
    L->v = v;
    L->su = u;
    L->sv = v;
    L->n = 0;
    float sdf = noc_pool_sample(NOC_POOL_PASS, word, size, u, v);
    float kpx = 2.0f * g0.z / (float)size;
    float dd;
#if NOC_EFFECTS
    float dist = (sdf - threshold) * 2.0f * spread;
    float ramp;
    float4 ft = noc_fx_texels(fx, kpx, spread, &ramp);
    float4 shadow = vload4(0, fx->shadow_color);
    if (shadow.w > 0.0f) {
        L->su = u - ft.z / (float)size;
        L->sv = v - ft.w / (float)size;
        float ss = noc_pool_sample(NOC_POOL_PASS, word, size, L->su, L->sv);
        L->col[L->n] = shadow;
        L->op[L->n] =
            noc_clamp01((ss - threshold) * 2.0f * spread / ramp + 0.5f, 2.0f * spread / ramp, &dd);
        L->dm[L->n] = 0.0f;
        L->ds[L->n++] = dd;
    }
    if (ft.y > 0.0f) {
        float gl = noc_clamp01(1.0f + dist / ft.y, 2.0f * spread / ft.y, &dd);
        L->col[L->n] = vload4(0, fx->glow_color);
        L->op[L->n] = gl * gl;
        L->dm[L->n] = 2.0f * gl * dd;
        L->ds[L->n++] = 0.0f;
    }
    if (ft.x > 0.0f) {
        L->col[L->n] = vload4(0, fx->outline_color);
        L->op[L->n] = noc_clamp01((dist + ft.x) * kpx + 0.5f, 2.0f * spread * kpx, &dd);
        L->dm[L->n] = dd;
        L->ds[L->n++] = 0.0f;
    }
#endif
    L->col[L->n] = col;
    L->op[L->n] = noc_clamp01((sdf - threshold) * 2.0f * spread * noc_fill_k(kpx, spread) + 0.5f,
                              2.0f * spread * noc_fill_k(kpx, spread), &dd);
    L->dm[L->n] = dd;
    L->ds[L->n++] = 0.0f;
    return 1;
}

// The layers over each other (premultiplied); acc[k] is what layer k was drawn over.
__attribute__((always_inline)) float4 noc_layers_acc(const NocLayers* L, float4* acc) {
    float4 a4 = (float4)(0.0f);
    for (int k = 0; k < L->n; ++k) {
        acc[k] = a4;
        float a = L->col[k].w * L->op[k];
        a4 = (float4)(L->col[k].xyz * a, a) + (1.0f - a) * a4;
    }
    return a4;
}

// Covering layers of a pixel held at once; deeper stacks are walked in chunks of this many,
// recomputing the frame behind each chunk (exact, bounded private memory).
#define NOC_BACKWARD_CHUNK 16

// Global: (width, height) rounded up. Writes each pixel's loss (scale · Σ_RGBA smoothL1) to
// pixel_loss and its instances' cells.
// fr: the frame's scalars (kernel_contract.h, NocRasterFrame), the loss's beta and scale with them.
__kernel void raster_backward_pixels(__global const uint* bins, __global const float4* geo0,
                                     __global const float4* geo1, __global const float4* color,
                                     __global const uint* slot, NOC_POOL_ARG,
                                     __constant NocEffectParams* fx, const NocRasterFrame fr,
                                     __global const float4* target,
                                     __global const NocGradWindow* win, __global float2* cells,
                                     __global float* pixel_loss) {
    const uint tiles_x = fr.tiles_x, size = fr.size, width = fr.width, height = fr.height;
    const float threshold = fr.threshold, spread = fr.spread;
    const float4 background =
        (float4)(fr.background[0], fr.background[1], fr.background[2], fr.background[3]);
    const float beta = fr.beta, scale = fr.scale;
    uint x = get_global_id(0), y = get_global_id(1);
    if (x >= width || y >= height) return;
    uint tile = (y / NOC_RASTER_TILE) * tiles_x + x / NOC_RASTER_TILE;
    float2 p = (float2)((float)x + 0.5f, (float)y + 0.5f);
    __global const uint* list =
        bins + tiles_x * ((height + NOC_RASTER_TILE - 1) / NOC_RASTER_TILE) + 1;
    const uint k0 = bins[tile], k1 = bins[tile + 1];
    NocLayers L;
    float4 acc[4];
    // Forward: the frame and the number of covering instances; the frames behind the last
    // NOC_BACKWARD_CHUNK of them kept in a ring (layer j at j % NOC_BACKWARD_CHUNK).
    float4 behind[NOC_BACKWARD_CHUNK];
    uint inst[NOC_BACKWARD_CHUNK];
    float4 c = background;
    uint n = 0;
    for (uint k = k0; k < k1; ++k) {
        uint i = list[k];
        if (!noc_layers(NOC_POOL_PASS, slot[i], size, threshold, spread, fx, geo0[i], geo1[i],
                        color[i], p, &L))
            continue;
        behind[n % NOC_BACKWARD_CHUNK] = c;
        inst[n % NOC_BACKWARD_CHUNK] = i;
        float4 a4 = noc_layers_acc(&L, acc);
        c = a4 + (1.0f - a4.w) * c;
        ++n;
    }
    float4 t = target[y * width + x];
    float gx, gy, gz, gw;
    float loss = noc_smooth_l1(c.x - t.x, beta, &gx) + noc_smooth_l1(c.y - t.y, beta, &gy) +
                 noc_smooth_l1(c.z - t.z, beta, &gz) + noc_smooth_l1(c.w - t.w, beta, &gw);
    float4 G = (float4)(gx, gy, gz, gw);
    pixel_loss[y * width + x] = scale * loss;
    G *= scale;
    // Backward, near to far, a chunk at a time; every chunk but the nearest recomputes its
    // frames behind with a forward pass up to it.
    for (uint hi = n; hi > 0;) {
        uint lo = hi > NOC_BACKWARD_CHUNK ? hi - NOC_BACKWARD_CHUNK : 0;
        if (hi < n) {
            c = background;
            uint idx = 0;
            for (uint k = k0; k < k1 && idx < hi; ++k) {
                uint i = list[k];
                if (!noc_layers(NOC_POOL_PASS, slot[i], size, threshold, spread, fx, geo0[i],
                                geo1[i], color[i], p, &L))
                    continue;
                if (idx >= lo) {
                    behind[idx % NOC_BACKWARD_CHUNK] = c;
                    inst[idx % NOC_BACKWARD_CHUNK] = i;
                }
                float4 a4 = noc_layers_acc(&L, acc);
                c = a4 + (1.0f - a4.w) * c;
                ++idx;
            }
        }
        for (uint j = hi; j-- > lo;) {
            uint i = inst[j % NOC_BACKWARD_CHUNK];
            noc_layers(NOC_POOL_PASS, slot[i], size, threshold, spread, fx, geo0[i], geo1[i],
                       color[i], p, &L);
            float4 a4 = noc_layers_acc(&L, acc);
            // c = acc + (1 - acc.a) behind
            float4 b = behind[j % NOC_BACKWARD_CHUNK];
            float4 H = G;
            H.w -= dot(G, b);
            G *= 1.0f - a4.w;
            float gm = 0.0f, gs = 0.0f;
            for (int l = L.n - 1; l >= 0; --l) {
                float a = L.col[l].w * L.op[l];
                float da = dot(H.xyz, L.col[l].xyz - acc[l].xyz) + H.w * (1.0f - acc[l].w);
                H *= 1.0f - a;
                float dop = da * L.col[l].w;
                gm += dop * L.dm[l];
                gs += dop * L.ds[l];
            }
            const NocGradWindow r = win[i];
            cells[r.first + (uint)(((int)y - r.y0) * (r.x1 - r.x0 + 1) + ((int)x - r.x0))] =
                (float2)(gm, gs);
        }
        hi = lo;
    }
}

// Adds g times the bilinear weights of sample point (u, v) to the texels of `acc` it reads
// (texel centres, clamp to edge), as noc_sample_buffer reads them.
__attribute__((always_inline)) void noc_scatter_bilinear(__global float* acc, int size, float u,
                                                         float v, float g) {
    float x = u * (float)size - 0.5f, y = v * (float)size - 0.5f;
    float fx0 = floor(x), fy0 = floor(y);
    float fx = x - fx0, fy = y - fy0;
    int x0 = clamp((int)fx0, 0, size - 1), x1 = clamp((int)fx0 + 1, 0, size - 1);
    int y0 = clamp((int)fy0, 0, size - 1), y1 = clamp((int)fy0 + 1, 0, size - 1);
    acc[y0 * size + x0] += g * (1.0f - fx) * (1.0f - fy);
    acc[y0 * size + x1] += g * fx * (1.0f - fy);
    acc[y1 * size + x0] += g * (1.0f - fx) * fy;
    acc[y1 * size + x1] += g * fx * fy;
}

// Global: instances (rounded up). Instance i's texel gradient (size² floats at dinst + i size²):
// its window's cells scattered to the texels their samples read, pixel by pixel in row order
// (one work-item: a fixed order, no atomics). Most cells are 0 (saturated opacity) and skipped.
__kernel void raster_backward_scatter(uint n, uint size, __global const float4* geo0,
                                      __global const float4* geo1, __constant NocEffectParams* fx,
                                      __global const NocGradWindow* win,
                                      __global const float2* cells, __global float* dinst) {
    uint i = get_global_id(0);
    if (i >= n) return;
    __global float* acc = dinst + (size_t)i * size * size;
    for (uint t = 0; t < size * size; ++t)
        acc[t] = 0.0f;
    float4 g0 = geo0[i], g1 = geo1[i];
    const NocGradWindow r = win[i];
    int rw = r.x1 - r.x0 + 1;
    __global const float2* window = cells + r.first;
    float2 shift = (float2)(0.0f);
#if NOC_EFFECTS
    float ramp; // only the offsets are used here, and they do not depend on the spread
    float4 ft = noc_fx_texels(fx, 2.0f * g0.z / (float)size, 4.0f, &ramp);
    shift = (float2)(ft.z, ft.w) / (float)size;
#endif
    for (int y = r.y0; y <= r.y1; ++y)
        for (int x = r.x0; x <= r.x1; ++x) {
            float2 cell = window[(y - r.y0) * rw + (x - r.x0)];
            if (cell.x == 0.0f && cell.y == 0.0f) continue;
            // The pixel's sample point, as the pixel pass computed it.
            float2 d = (float2)((float)x + 0.5f, (float)y + 0.5f) - g0.xy;
            float lx = g1.x * d.x + g1.y * d.y, ly = -g1.y * d.x + g1.x * d.y;
            float u = lx / (2.0f * g0.z) + 0.5f, v = ly / (2.0f * g0.z) + 0.5f;
            if (cell.x != 0.0f) noc_scatter_bilinear(acc, (int)size, u, v, cell.x);
            if (cell.y != 0.0f)
                noc_scatter_bilinear(acc, (int)size, u - shift.x, v - shift.y, cell.y);
        }
}

// Global: (size², textures). Texture t's texel gradient: the sum of its instances' (those in
// tex_instances[tex_offsets[t] .. tex_offsets[t + 1]), in index order) into dtex (textures ×
// size² floats).
__kernel void raster_backward_reduce(uint size, __global const uint* tex_offsets,
                                     __global const uint* tex_instances,
                                     __global const float* dinst, __global float* dtex) {
    uint j = get_global_id(0), t = get_global_id(1);
    uint n = size * size;
    if (j >= n) return;
    float sum = 0.0f;
    for (uint k = tex_offsets[t]; k < tex_offsets[t + 1]; ++k)
        sum += dinst[(size_t)tex_instances[k] * n + j];
    dtex[(size_t)t * n + j] = sum;
}

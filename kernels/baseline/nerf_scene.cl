// The NeRF-MLP baseline in the real-time scene: the rasterizer's binned, depth-sorted tile lists
// (render/rasterizer.cl, bin_* and sort_tiles) composited as its `shade` does without effects,
// but each instance's opacity comes from running its glyph's network at the pixel (in the band
// of the glyph's mask) instead of sampling a texture: inference of every covered pixel, every
// frame. Needs model/vector_sum.cl, render/render_path.cl and baseline/nerf.cl before it. Twin:
// render_scene_opacity_reference with nerf_scene_opacity_reference.
//
// A work-item shades NOC_TILE pixels of a row (one tile of network inputs); slot[i] is instance
// i's glyph (its model in P, its mask in masks, size×size each).
#if NOC_RASTER_TILE % NOC_TILE != 0
#error "a work-item's pixels must share one screen tile"
#endif

// fr: the frame's scalars (kernel_contract.h, NocRasterFrame).
__kernel void nerf_scene_shade(__global const uint* list, __global const uint* offsets,
                               __global const float4* geo0, __global const float4* geo1,
                               __global const float4* color, __global const uint* slot,
                               __global const float* P, __global const uchar* masks,
                               const NocRasterFrame fr, __global uint* frame) {
    const uint tiles_x = fr.tiles_x, size = fr.size, width = fr.width, height = fr.height;
    const float threshold = fr.threshold, spread = fr.spread;
    const float4 background =
        (float4)(fr.background[0], fr.background[1], fr.background[2], fr.background[3]);
    uint x0 = get_global_id(0) * NOC_TILE, y = get_global_id(1);
    if (x0 >= width || y >= height) return;
    uint tile = (y / NOC_RASTER_TILE) * tiles_x + x0 / NOC_RASTER_TILE;
    float4 c[NOC_TILE];
    for (int t = 0; t < NOC_TILE; ++t)
        c[t] = background; // premultiplied
    float enc[NOC_TILE * NERF_INPUTS];
    float act[NERF_HIDDEN_LAYERS * NOC_TILE * NERF_HIDDEN];
    for (uint k = offsets[tile]; k < offsets[tile + 1]; ++k) {
        uint i = list[k];
        float4 g0 = geo0[i], g1 = geo1[i];
        uint glyph = slot[i];
        __global const uchar* mask = masks + (size_t)glyph * size * size;
        float u[NOC_TILE], v[NOC_TILE];
        uchar m[NOC_TILE];
        int band = 0;
        for (int t = 0; t < NOC_TILE; ++t) {
            float2 d = (float2)((float)(x0 + (uint)t) + 0.5f, (float)y + 0.5f) - g0.xy;
            float lx = g1.x * d.x + g1.y * d.y, ly = -g1.y * d.x + g1.x * d.y;
            u[t] = lx / (2.0f * g0.z) + 0.5f;
            v[t] = ly / (2.0f * g0.z) + 0.5f;
            bool in =
                u[t] >= 0.0f && u[t] < 1.0f && v[t] >= 0.0f && v[t] < 1.0f && x0 + (uint)t < width;
            m[t] = in ? mask[min((uint)(v[t] * (float)size), size - 1) * size +
                             min((uint)(u[t] * (float)size), size - 1)]
                      : 0xFF; // not covered
            band |= m[t] == NOC_MASK_BAND;
        }
        int any = 0;
        for (int t = 0; t < NOC_TILE; ++t)
            any |= m[t] != 0xFF;
        if (!any) continue;
        float sdf[NOC_TILE];
        if (band) {
            for (int t = 0; t < NOC_TILE; ++t)
                nerf_encode((float2)(clamp(u[t], 0.0f, 1.0f), clamp(1.0f - v[t], 0.0f, 1.0f)),
                            enc + t * NERF_INPUTS);
            nerf_forward(P + (size_t)glyph * NERF_PARAMS, enc, act, sdf);
        }
        float4 col = color[i];
        float kpx = 2.0f * g0.z / (float)size; // on-screen pixels per texel
        for (int t = 0; t < NOC_TILE; ++t) {
            if (m[t] == 0xFF) continue;
            float s = m[t] == NOC_MASK_BAND ? sdf[t] : (m[t] == NOC_MASK_INTERIOR ? 1.0f : 0.0f);
            float a = col.w * noc_opacity(s, threshold, spread, kpx);
            c[t] = (float4)(col.xyz * a, a) + (1.0f - a) * c[t];
        }
    }
    for (uint t = 0; t < NOC_TILE && x0 + t < width; ++t) {
        uint4 q = convert_uint4_sat_rte(clamp(c[t], 0.0f, 1.0f) * 255.0f);
        frame[y * width + x0 + t] = q.x | (q.y << 8) | (q.z << 16) | (q.w << 24);
    }
}

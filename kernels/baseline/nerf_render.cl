// The NeRF-MLP baseline drawn: the network at the centre of every pixel of the glyph's band (it
// has no texture to sample), interior and exterior from the valid-region mask, alpha-tested and
// blended as render/render_path.cl does. Needs model/vector_sum.cl, render/render_path.cl and
// baseline/nerf.cl before it.
//
// Global (ceil(out_w / NOC_TILE), out_h, count): NOC_TILE pixels of a row per work-item, models
// first .. first + count - 1 of P (masks: size×size per model) into `count` images back to back,
// top row first; k is the render's pixels per texel.
__kernel void nerf_render(__global const float* P, __global const uchar* masks, uint size,
                          uint first, uint out_w, uint out_h, float threshold, float spread,
                          float k, float fore, float back, __global float* out) {
    uint x0 = get_global_id(0) * NOC_TILE, y = get_global_id(1), z = get_global_id(2);
    if (x0 >= out_w || y >= out_h) return;
    uint model = first + z;
    __global const uchar* mask = masks + (size_t)model * size * size;
    // The texel holding each pixel's centre (integers, as the twin finds it).
    uint row = (2 * y + 1) * size / (2 * out_h);
    uchar m[NOC_TILE];
    int band = 0;
    for (int t = 0; t < NOC_TILE; ++t) {
        uint x = min(x0 + (uint)t, out_w - 1); // a short last tile repeats its last pixel
        m[t] = mask[row * size + (2 * x + 1) * size / (2 * out_w)];
        band |= m[t] == NOC_MASK_BAND;
    }
    float sdf[NOC_TILE];
    if (band) {
        float enc[NOC_TILE * NERF_INPUTS];
        float act[NERF_HIDDEN_LAYERS * NOC_TILE * NERF_HIDDEN];
        float v = 1.0f - ((float)y + 0.5f) / (float)out_h;
        for (int t = 0; t < NOC_TILE; ++t) {
            uint x = min(x0 + (uint)t, out_w - 1);
            nerf_encode((float2)(((float)x + 0.5f) / (float)out_w, v), enc + t * NERF_INPUTS);
        }
        nerf_forward(P + (size_t)model * NERF_PARAMS, enc, act, sdf);
    }
    __global float* o = out + (size_t)z * out_w * out_h + (size_t)y * out_w;
    for (uint t = 0; t < NOC_TILE && x0 + t < out_w; ++t) {
        float d = m[t] == NOC_MASK_BAND ? sdf[t] : (m[t] == NOC_MASK_INTERIOR ? 1.0f : 0.0f);
        o[x0 + t] = noc_blend(fore, back, noc_opacity(d, threshold, spread, k));
    }
}

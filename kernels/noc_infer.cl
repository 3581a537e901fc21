// Inference of every glyph's S×S texture from its model (texel centres, top row first):
// band texels through the network (clamped to [0, 1]), interior exactly 1, exterior exactly
// 0. Requires noc_model.cl before it. Global: (ceil(S*S / NOC_TILE), G).
__kernel void infer_textures(__global const float* P, __global const uint* dir,
                             __global const uchar* masks, uint size, __global float* out) {
    uint tile = get_global_id(0);
    uint g = get_global_id(1);
    uint n = size * size;
    uint first = tile * NOC_TILE;
    if (first >= n) return;
    float x[NOC_TILE * NOC_INPUTS];
    float act[NOC_HIDDEN_LAYERS * NOC_TILE * NOC_HIDDEN];
    float o[NOC_TILE];
    for (int t = 0; t < NOC_TILE; ++t) {
        uint i = min(first + (uint)t, n - 1);
        uint row = i / size, col = i % size;
        float2 pos = (float2)(((float)col + 0.5f) / (float)size,
                              ((float)(size - row) - 0.5f) / (float)size);
        noc_encode(P, dir, g, pos, x + t * NOC_INPUTS);
    }
    noc_mlp_forward(P, dir, g, x, act, o);
    for (int t = 0; t < NOC_TILE; ++t) {
        uint i = first + (uint)t;
        if (i >= n) break;
        uchar m = masks[g * n + i];
        out[g * n + i] = m == 1 ? clamp(o[t], 0.0f, 1.0f) : (m == 2 ? 1.0f : 0.0f);
    }
}

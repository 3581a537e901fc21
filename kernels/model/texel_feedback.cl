// Image-space feedback into the cache (docs/design.md, "Edit feedback"): the network at the texel
// centres of a size×size grid, forward (the texture an edit renders, every texel through the
// network: no mask hides an edit) and backward from a gradient per texel into the gradient blocks
// of train_step, which adam_step then applies. Requires model/model.cl and model/train.cl before
// it. Twin: reference_texel_forward / reference_texel_backward in
// src/noc/model/train_reference.cpp.

// tex: models × size² clamped network outputs, top row first. Global: (tiles of NOC_TILE
// texels, models).
__kernel void texel_forward(__global const float* P, __global const uint* dir, uint size,
                            __global float* tex) {
    uint tile = get_global_id(0), g = get_global_id(1);
    uint n = size * size, first = tile * NOC_TILE;
    if (first >= n) return;
    float x[NOC_TILE * NOC_INPUTS];
    float act[NOC_HIDDEN_LAYERS * NOC_TILE * NOC_HIDDEN];
    float out[NOC_TILE];
    for (int t = 0; t < NOC_TILE; ++t)
        noc_encode(P, dir, g, noc_texel_pos(min(first + (uint)t, n - 1), size), x + t * NOC_INPUTS);
    noc_mlp_forward(P, dir, g, x, act, out);
    for (uint t = 0; t < NOC_TILE && first + t < n; ++t)
        tex[(size_t)g * n + first + t] = clamp(out[t], 0.0f, 1.0f);
}

// The upstream gradient of a texel through the texture's clamp to [0, 1]: zero where the output
// is saturated and the gradient would push it further out (the clamp's derivative), passed on
// where it pulls the output back into range (otherwise a texel pushed past 0 or 1 by a bad
// initialisation could never return; docs/design.md, "Edit feedback").
__attribute__((always_inline)) float noc_clamp_upstream(float out, float g) {
    return (out <= 0.0f && g > 0.0f) || (out >= 1.0f && g < 0.0f) ? 0.0f : g;
}

// dtex: models × size² d(loss)/d(texel). Work-item (chunk c, model g) owns gradient block
// g * NOC_CHUNKS + c (as in train_step) and the texels [c * per, (c + 1) * per) of its model, in
// order: deterministic without atomics. Tiles whose texels all have zero gradient are skipped.
__kernel void texel_backward(__global const float* P, __global const float* PT,
                             __global const uint* dir, __global float* Gr,
                             __global const uint* gdir, uint size, __global const float* dtex) {
    uint c = get_global_id(0), g = get_global_id(1);
    if (c >= NOC_CHUNKS) return;
    uint n = size * size;
    uint per = (n + NOC_CHUNKS - 1) / NOC_CHUNKS;
    uint begin = min(c * per, n), end = min(begin + per, n);
    uint gmodel = g * NOC_CHUNKS + c;
    uint level_off[NOC_LEVELS], glevel_off[NOC_LEVELS];
    noc_level_offsets(dir, g, level_off);
    noc_level_offsets(gdir, gmodel, glevel_off);
    __global const float* dt = dtex + (size_t)g * n;
    for (uint s0 = begin; s0 < end; s0 += NOC_TILE) {
        bool any = false;
        for (uint t = 0; t < NOC_TILE && s0 + t < end; ++t)
            any = any || dt[s0 + t] != 0.0f;
        if (!any) continue;
        uint cidx[NOC_TILE][NOC_CELLS];
        float cw[NOC_TILE][NOC_CELLS];
        float x[NOC_TILE * NOC_INPUTS];
        float act[NOC_HIDDEN_LAYERS * NOC_TILE * NOC_HIDDEN];
        float out[NOC_TILE], dout[NOC_TILE], dx[NOC_TILE * NOC_INPUTS];
        for (int t = 0; t < NOC_TILE; ++t) {
            uint i = min(s0 + (uint)t, end - 1);
            noc_cells(noc_texel_pos(i, size), cidx[t], cw[t]);
            noc_encode_cells(P, level_off, cidx[t], cw[t], x + t * NOC_INPUTS);
        }
        noc_mlp_forward(P, dir, g, x, act, out);
        for (int t = 0; t < NOC_TILE; ++t)
            dout[t] = s0 + (uint)t < end ? noc_clamp_upstream(out[t], dt[s0 + t]) : 0.0f;
        noc_mlp_backward(P, PT, dir, g, Gr, gdir, gmodel, x, act, dout, dx);
        for (int t = 0; t < NOC_TILE; ++t)
            noc_encode_backward_cells(Gr, glevel_off, cidx[t], cw[t], dx + t * NOC_INPUTS);
    }
}

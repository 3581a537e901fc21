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

// dtex: models × size² d(loss)/d(texel). Chunk c of a model's texels is [c * per, (c + 1) * per)
// with per = ceil(size² / NOC_CHUNKS); it owns gradient block model * NOC_CHUNKS + c (as in
// train_step) and adds its texels' terms in order: deterministic without atomics. A launch runs
// positions [st.chunk_begin, st.chunk_end) of every chunk (the other fields of st are unused but
// round). Tiles of NOC_TILE texels whose gradients are all zero are skipped.
__attribute__((always_inline)) uint2 noc_texel_range(uint c, uint n, NocTrainStep st) {
    uint per = (n + NOC_CHUNKS - 1) / NOC_CHUNKS;
    uint cbegin = min(c * per, n), cend = min(cbegin + per, n);
    return (uint2)(min(cbegin + st.chunk_begin, cend), min(cbegin + st.chunk_end, cend));
}

__attribute__((always_inline)) bool noc_texel_tile_has_gradient(__global const float* dt, uint s0,
                                                                uint end) {
    bool any = false;
    for (uint t = 0; t < NOC_TILE && s0 + t < end; ++t)
        any = any || dt[s0 + t] != 0.0f;
    return any;
}

// The tile shape: a work-item per (chunk, model), NDRange(NOC_CHUNKS, models) in work-groups of
// one.
__kernel void texel_backward(__global const float* P, __global const float* PT,
                             __global const uint* dir, __global float* Gr,
                             __global const uint* gdir, __global const float* dtex, uint size,
                             const NocTrainStep st) {
    uint c = get_global_id(0), g = get_global_id(1);
    if (c >= NOC_CHUNKS) return;
    uint n = size * size;
    uint2 range = noc_texel_range(c, n, st);
    uint begin = range.x, end = range.y;
    uint gmodel = g * NOC_CHUNKS + c;
    uint level_off[NOC_LEVELS], glevel_off[NOC_LEVELS];
    noc_level_offsets(dir, g, level_off);
    noc_level_offsets(gdir, gmodel, glevel_off);
    __global const float* dt = dtex + (size_t)g * n;
    for (uint s0 = begin; s0 < end; s0 += NOC_TILE) {
        if (!noc_texel_tile_has_gradient(dt, s0, end)) continue;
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

// The work-group shape (model/train.cl): a work-group per (chunk, model), NDRange(L *
// NOC_CHUNKS, models) in work-groups of L, rounds of st.round samples gathered from the tiles
// that have gradient (the tile shape's tiles, padding included, in its order), so both shapes
// give bit-identical gradients. tiles: st.round / NOC_TILE + 2 uints of __local (the round's
// tile starts, then its tile count and the scan's position).
__kernel void texel_backward_group(__global const float* P, __global const float* PT,
                                   __global const uint* dir, __global float* Gr,
                                   __global const uint* gdir, __global const float* dtex, uint size,
                                   const NocTrainStep st, __local float4* smp,
                                   __local float* scratch, __local uint* tiles) {
    const uint c = get_group_id(0), g = get_group_id(1);
    NocGroupScratch w = noc_group_scratch(smp, scratch, st.round);
    const uint per_round = st.round / NOC_TILE;
    __local uint* state = tiles + per_round;
    uint n = size * size;
    uint2 range = noc_texel_range(c, n, st);
    uint begin = range.x, end = range.y;
    uint gmodel = g * NOC_CHUNKS + c;
    uint level_off[NOC_LEVELS], glevel_off[NOC_LEVELS], off[NOC_LAYERS], goff[NOC_LAYERS];
    noc_level_offsets(dir, g, level_off);
    noc_level_offsets(gdir, gmodel, glevel_off);
    noc_layer_offsets(dir, g, off);
    noc_layer_offsets(gdir, gmodel, goff);
    __global const float* dt = dtex + (size_t)g * n;
    if (w.lid == 0) state[1] = begin;
    for (;;) {
        if (w.lid == 0) { // the next tiles with gradient, in order
            uint found = 0, s0 = state[1];
            for (; s0 < end && found < per_round; s0 += NOC_TILE)
                if (noc_texel_tile_has_gradient(dt, s0, end)) tiles[found++] = s0;
            state[0] = found;
            state[1] = s0;
        }
        barrier(CLK_LOCAL_MEM_FENCE);
        const uint found = state[0]; // the same for every work-item: the loop ends uniformly
        if (found == 0) break;
        const uint ns = found * NOC_TILE;
        for (uint s = w.lid; s < ns; s += w.L) {
            uint i = min(tiles[s / NOC_TILE] + s % NOC_TILE, end - 1);
            w.smp[s] = (float4)(noc_texel_pos(i, size), 0.0f, 0.0f);
            noc_group_encode(P, level_off, w, s);
        }
        noc_group_forward(P, off, w, ns, w.lsum); // the outputs, in lsum
        for (uint s = w.lid; s < ns; s += w.L) {
            uint i = tiles[s / NOC_TILE] + s % NOC_TILE;
            w.dout[s] = i < end ? noc_clamp_upstream(w.lsum[s], dt[i]) : 0.0f;
        }
        barrier(CLK_LOCAL_MEM_FENCE);
        noc_group_backward(P, PT, off, Gr, goff, glevel_off, w, ns);
    }
}

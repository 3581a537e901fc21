// Batched training of G NOC models (docs/design.md, "Training"): one train_step launch serves
// every glyph, then one adam_step launch. Requires model/smooth_l1.cl, model/adam.cl,
// model/batch_samples.cl, model/train_chunk.cl and model/model.cl before it.
//
// Determinism without float atomics: work-item (chunk c, glyph g) owns the gradient block
// g * NOC_CHUNKS + c of a gradient buffer laid out like the parameters (CBL with
// G * NOC_CHUNKS models), accumulating its samples in a fixed order; adam_step sums the
// NOC_CHUNKS blocks of a glyph in a fixed order and zeroes them for the next step. A glyph's
// result therefore does not depend on which other glyphs train beside it.

// pool: float4 (x, y, target sdf, unused) per sample, positions in the unit square; each glyph's
// sections of it (centres, near, band, in order) and of the pixels, and its seed, in glyphs.
// pixels: the image phase's samples (docs/design.md, "Image-space training"), float4 (x, y,
// target coverage, slope) per pixel centre, where slope = 2 r k turns the network's normalised
// output into the pixel's opacity at k pixels per texel, or (x, y, target sdf, -weight) for a
// texel centre near the outline, an SDF sample of that weight. Batch positions [take_centres +
// take_near, ... + take_pixels) take pixels; take_pixels = 0 is the SDF training alone.
//
// The tile shape (CPUs): a work-item per (chunk, glyph), NDRange(NOC_CHUNKS, G) in work-groups
// of one, walking its positions in tiles of NOC_TILE samples.
__kernel void train_step(__global const float* P, __global const float* PT,
                         __global const uint* dir, __global float* Gr, __global const uint* gdir,
                         __global const float4* pool, __global const float4* pixels,
                         __global const NocGlyphInfo* glyphs, const NocTrainStep st,
                         __global float* loss_out) {
    uint c = get_global_id(0);
    uint g = get_global_id(1);
    if (c >= NOC_CHUNKS) return;
    uint per = st.batch / NOC_CHUNKS;
    NocGlyphPool q = noc_glyph_pool(glyphs, g, st);
    uint gmodel = g * NOC_CHUNKS + c;
    if (q.nc + q.nn + q.nb == 0) {
        // A glyph without band texels (a space, a degenerate outline): nothing to learn, and
        // nothing of the pool is its own. Its gradient blocks stay zero; Adam leaves it as is.
        loss_out[gmodel] = 0.0f;
        return;
    }
    uint seed = noc_step_seed(q.seed, st.step);
    float loss = noc_chunk_loss_begin(loss_out, gmodel, st);
    float inv_batch = 1.0f / (float)st.batch;
    uint level_off[NOC_LEVELS], glevel_off[NOC_LEVELS];
    noc_level_offsets(dir, g, level_off);
    noc_level_offsets(gdir, gmodel, glevel_off);
    for (uint s0 = c * per + st.chunk_begin; s0 < c * per + st.chunk_end; s0 += NOC_TILE) {
        uint cidx[NOC_TILE][NOC_CELLS];
        float cw[NOC_TILE][NOC_CELLS];
        float target[NOC_TILE], slope[NOC_TILE];
        float x[NOC_TILE * NOC_INPUTS];
        float act[NOC_HIDDEN_LAYERS * NOC_TILE * NOC_HIDDEN];
        float out[NOC_TILE], dout[NOC_TILE], dx[NOC_TILE * NOC_INPUTS];
        for (int t = 0; t < NOC_TILE; ++t) {
            float4 p =
                noc_batch_sample(pool, q.begin, q.nc, q.nn, q.nb, pixels, q.pbegin, q.np, seed,
                                 s0 + (uint)t, st.take_centres, st.take_near, st.take_pixels);
            target[t] = p.z;
            slope[t] = p.w;
            noc_cells(p.xy, cidx[t], cw[t]);
            noc_encode_cells(P, level_off, cidx[t], cw[t], x + t * NOC_INPUTS);
        }
        noc_mlp_forward(P, dir, g, x, act, out);
        for (int t = 0; t < NOC_TILE; ++t)
            loss += noc_train_loss(out[t], target[t], slope[t], st.huber_beta, st.image_weight,
                                   inv_batch, dout + t);
        noc_mlp_backward(P, PT, dir, g, Gr, gdir, gmodel, x, act, dout, dx);
        for (int t = 0; t < NOC_TILE; ++t)
            noc_encode_backward_cells(Gr, glevel_off, cidx[t], cw[t], dx + t * NOC_INPUTS);
    }
    loss_out[gmodel] = noc_chunk_loss_end(loss, st);
}

// The work-group shape (GPUs): a work-group per (chunk, model), walking its positions in rounds
// of R samples that its work-items share: each output unit, weight and grid feature belongs to
// one work-item, which adds its samples' terms in position order. Every gradient entry
// therefore receives the same operations in the same order as in the tile shape, whatever the
// work-group size L, the round size or the launches a step is split into: the two shapes give
// bit-identical gradients. The phases below serve train_step_group and texel_backward_group
// (model/texel_feedback.cl); each is entered by the whole work-group (barriers inside).
//
// Scratch (__local, per round): smp [R] the samples (xy: position); x [R][NOC_INPUTS] the
// encodings, then d(loss)/d(encoding); act [NOC_HIDDEN_LAYERS][R][NOC_HIDDEN] the post-ReLU
// activations, each layer then its deltas; dout [R]; lsum [R] the samples' losses.
typedef struct {
    __local float4* smp;
    __local float* x;
    __local float* act;
    __local float* dout;
    __local float* lsum;
    uint R, lid, L;
} NocGroupScratch;

__attribute__((always_inline)) NocGroupScratch noc_group_scratch(__local float4* smp,
                                                                 __local float* scratch, uint R) {
    NocGroupScratch w;
    w.smp = smp;
    w.x = scratch;
    w.act = w.x + R * NOC_INPUTS;
    w.dout = w.act + NOC_HIDDEN_LAYERS * R * NOC_HIDDEN;
    w.lsum = w.dout + R;
    w.R = R;
    w.lid = get_local_id(0);
    w.L = get_local_size(0);
    return w;
}

// Encodes sample s (its position in smp[s]) into x.
__attribute__((always_inline)) void noc_group_encode(__global const float* P, const uint* level_off,
                                                     NocGroupScratch w, uint s) {
    uint cidx[NOC_CELLS];
    float cw[NOC_CELLS], x[NOC_INPUTS];
    noc_cells(w.smp[s].xy, cidx, cw);
    noc_encode_cells(P, level_off, cidx, cw, x);
    for (int k = 0; k < NOC_INPUTS; ++k)
        w.x[s * NOC_INPUTS + k] = x[k];
}

// Hidden layers forward over the round's n encoded samples, a (sample, unit) per work-item
// step; then each sample's output into `out` (the output's sum in the tile shape's vector order).
// Starts with a barrier (the encodings), ends with one.
__attribute__((always_inline)) void noc_group_forward(__global const float* P, const uint* off,
                                                      NocGroupScratch w, uint n,
                                                      __local float* out) {
    barrier(CLK_LOCAL_MEM_FENCE);
    for (int l = 0; l < NOC_HIDDEN_LAYERS; ++l) {
        const uint in = l == 0 ? NOC_INPUTS : NOC_HIDDEN;
        __local const float* a = l == 0 ? w.x : w.act + (l - 1) * w.R * NOC_HIDDEN;
        __local float* o = w.act + l * w.R * NOC_HIDDEN;
        __global const float* W = P + off[l];
        __global const float* B = W + in * NOC_HIDDEN;
        for (uint e = w.lid; e < n * NOC_HIDDEN; e += w.L) {
            uint s = e / NOC_HIDDEN, j = e % NOC_HIDDEN;
            float acc = B[j];
            for (uint k = 0; k < in; ++k)
                acc = fma(a[s * in + k], W[k * NOC_HIDDEN + j], acc);
            o[s * NOC_HIDDEN + j] = fmax(acc, 0.0f);
        }
        barrier(CLK_LOCAL_MEM_FENCE);
    }
    __local const float* last = w.act + (NOC_HIDDEN_LAYERS - 1) * w.R * NOC_HIDDEN;
    __global const float* Wo = P + off[NOC_HIDDEN_LAYERS];
    for (uint s = w.lid; s < n; s += w.L) {
        float16 sum = (float16)(0.0f);
        for (int v = 0; v < NOC_NV; ++v)
            sum = fma(vload16(v, last + s * NOC_HIDDEN), vload16(v, Wo), sum);
        out[s] = noc_hsum16(sum) + Wo[NOC_HIDDEN];
    }
    barrier(CLK_LOCAL_MEM_FENCE);
}

// Backward over the round's n samples from dout (set, then a barrier): every gradient of model
// gmodel's block, added in sample order. Ends with a barrier (the next round overwrites scratch).
__attribute__((always_inline)) void noc_group_backward(__global const float* P,
                                                       __global const float* PT, const uint* off,
                                                       __global float* Gr, const uint* goff,
                                                       const uint* glevel_off, NocGroupScratch w,
                                                       uint n) {
    __local float* last = w.act + (NOC_HIDDEN_LAYERS - 1) * w.R * NOC_HIDDEN;
    __global const float* Wo = P + off[NOC_HIDDEN_LAYERS];
    __global float* GWo = Gr + goff[NOC_HIDDEN_LAYERS];
    if (w.lid == 0) {
        // The output bias: the tile shape adds each tile's sum.
        float gb = GWo[NOC_HIDDEN];
        for (uint t0 = 0; t0 < n; t0 += NOC_TILE) {
            float db = 0.0f;
            for (uint t = t0; t < t0 + NOC_TILE && t < n; ++t)
                db += w.dout[t];
            gb += db;
        }
        GWo[NOC_HIDDEN] = gb;
    }
    // Output weights, and the last hidden layer's deltas in place of its activations.
    for (uint j = w.lid; j < NOC_HIDDEN; j += w.L) {
        float gw = GWo[j], wj = Wo[j];
        for (uint s = 0; s < n; ++s) {
            float at = last[s * NOC_HIDDEN + j];
            gw = fma(w.dout[s], at, gw);
            last[s * NOC_HIDDEN + j] = at > 0.0f ? wj * w.dout[s] : 0.0f;
        }
        GWo[j] = gw;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    // Hidden layers backward: layer l's deltas are in act[l].
    for (int l = NOC_HIDDEN_LAYERS - 1; l >= 0; --l) {
        const uint in = l == 0 ? NOC_INPUTS : NOC_HIDDEN;
        __local float* a = l == 0 ? w.x : w.act + (l - 1) * w.R * NOC_HIDDEN;
        __local const float* d = w.act + l * w.R * NOC_HIDDEN;
        __global float* GW = Gr + goff[l];
        __global float* GB = GW + in * NOC_HIDDEN;
        for (uint j = w.lid; j < NOC_HIDDEN; j += w.L) {
            float gb = GB[j];
            for (uint s = 0; s < n; ++s)
                gb += d[s * NOC_HIDDEN + j];
            GB[j] = gb;
        }
        for (uint e = w.lid; e < in * NOC_HIDDEN; e += w.L) {
            uint k = e / NOC_HIDDEN, j = e % NOC_HIDDEN;
            float gw = GW[e];
            for (uint s = 0; s < n; ++s)
                gw = fma(a[s * in + k], d[s * NOC_HIDDEN + j], gw);
            GW[e] = gw;
        }
        barrier(CLK_LOCAL_MEM_FENCE); // every read of a is done before it is overwritten
        if (l > 0) {
            // The layer below's deltas, from the transposed weights [out][in].
            __global const float* WT = PT + off[l];
            for (uint e = w.lid; e < n * NOC_HIDDEN; e += w.L) {
                uint s = e / NOC_HIDDEN, k = e % NOC_HIDDEN;
                float acc = 0.0f;
                for (uint j = 0; j < NOC_HIDDEN; ++j)
                    acc = fma(d[s * NOC_HIDDEN + j], WT[j * NOC_HIDDEN + k], acc);
                a[s * NOC_HIDDEN + k] = a[s * NOC_HIDDEN + k] > 0.0f ? acc : 0.0f;
            }
        } else {
            // d(loss)/d(encoding), in the tile shape's vector order.
            __global const float* W = P + off[0];
            for (uint e = w.lid; e < n * NOC_INPUTS; e += w.L) {
                uint s = e / NOC_INPUTS, k = e % NOC_INPUTS;
                float16 acc = (float16)(0.0f);
                for (int v = 0; v < NOC_NV; ++v)
                    acc = fma(vload16(v, W + k * NOC_HIDDEN), vload16(v, d + s * NOC_HIDDEN), acc);
                w.x[s * NOC_INPUTS + k] = noc_hsum16(acc);
            }
        }
        barrier(CLK_LOCAL_MEM_FENCE);
    }
    // Grid gradients: a (level, feature) per work-item, its samples' corners in order.
    for (uint e = w.lid; e < NOC_INPUTS; e += w.L) {
        int l = (int)(e / NOC_FEATURES);
        uint f = e % NOC_FEATURES;
        __global float* G = Gr + glevel_off[l];
        for (uint s = 0; s < n; ++s) {
            uint idx[4];
            float cw[4];
            noc_cell(l, w.smp[s].xy, idx, cw);
            float dl = w.x[s * NOC_INPUTS + e];
            for (int q = 0; q < 4; ++q) {
                uint i = idx[q] * NOC_FEATURES + f;
                G[i] = fma(cw[q], dl, G[i]);
            }
        }
    }
    barrier(CLK_LOCAL_MEM_FENCE);
}

// Training in the work-group shape: NDRange(L * NOC_CHUNKS, G) in work-groups of L (any size the
// device allows), rounds of st.round samples; arguments as train_step's, then the scratch.
__kernel void train_step_group(__global const float* P, __global const float* PT,
                               __global const uint* dir, __global float* Gr,
                               __global const uint* gdir, __global const float4* pool,
                               __global const float4* pixels, __global const NocGlyphInfo* glyphs,
                               const NocTrainStep st, __global float* loss_out, __local float4* smp,
                               __local float* scratch) {
    const uint c = get_group_id(0), g = get_group_id(1);
    NocGroupScratch w = noc_group_scratch(smp, scratch, st.round);
    uint per = st.batch / NOC_CHUNKS;
    NocGlyphPool q = noc_glyph_pool(glyphs, g, st);
    uint gmodel = g * NOC_CHUNKS + c;
    if (q.nc + q.nn + q.nb == 0) { // the whole work-group leaves: no barrier is left waiting
        if (w.lid == 0) loss_out[gmodel] = 0.0f;
        return;
    }
    uint seed = noc_step_seed(q.seed, st.step);
    float inv_batch = 1.0f / (float)st.batch;
    float loss = noc_chunk_loss_begin(loss_out, gmodel, st);
    uint level_off[NOC_LEVELS], glevel_off[NOC_LEVELS], off[NOC_LAYERS], goff[NOC_LAYERS];
    noc_level_offsets(dir, g, level_off);
    noc_level_offsets(gdir, gmodel, glevel_off);
    noc_layer_offsets(dir, g, off);
    noc_layer_offsets(gdir, gmodel, goff);
    for (uint r0 = st.chunk_begin; r0 < st.chunk_end; r0 += w.R) {
        const uint n = min(w.R, st.chunk_end - r0);
        for (uint s = w.lid; s < n; s += w.L) {
            w.smp[s] =
                noc_batch_sample(pool, q.begin, q.nc, q.nn, q.nb, pixels, q.pbegin, q.np, seed,
                                 c * per + r0 + s, st.take_centres, st.take_near, st.take_pixels);
            noc_group_encode(P, level_off, w, s);
        }
        noc_group_forward(P, off, w, n, w.lsum); // the outputs, in lsum for now
        for (uint s = w.lid; s < n; s += w.L) {
            float4 p = w.smp[s];
            float d;
            w.lsum[s] =
                noc_train_loss(w.lsum[s], p.z, p.w, st.huber_beta, st.image_weight, inv_batch, &d);
            w.dout[s] = d;
        }
        barrier(CLK_LOCAL_MEM_FENCE);
        if (w.lid == 0)
            for (uint s = 0; s < n; ++s)
                loss += w.lsum[s];
        noc_group_backward(P, PT, off, Gr, goff, glevel_off, w, n);
    }
    if (w.lid == 0) loss_out[gmodel] = noc_chunk_loss_end(loss, st);
}

// Adam over every parameter of every model; gid = flat index into the parameter
// buffer (G models). s: this step's learning rate, Adam's constants and bias corrections.
// PT, the transposed copy the backward pass reads, is kept in step: layer weights [in][out]
// land at [out][in], everything else at the same index.
__kernel void adam_step(__global float* P, __global float* PT, __global float* M, __global float* V,
                        __global float* Gr, __global const uint* dir, __global const uint* gdir,
                        uint components, uint models, const NocAdamStep s) {
    uint i = get_global_id(0);
    for (uint c = 0; c < components; ++c) {
        uint off = dir[3 * c], stride = dir[3 * c + 1], size = dir[3 * c + 2];
        if (i < off || i >= off + stride * models) continue;
        uint m = (i - off) / stride, within = (i - off) % stride;
        if (within >= size) return; // alignment padding
        uint gbase = gdir[3 * c] + within, gstride = gdir[3 * c + 1];
        float grad = 0.0f;
        for (uint k = 0; k < NOC_CHUNKS; ++k) {
            uint j = gbase + (m * NOC_CHUNKS + k) * gstride;
            grad += Gr[j];
            Gr[j] = 0.0f;
        }
        float p = noc_adam_update(P[i], grad, M + i, V + i, s);
        P[i] = p;
        uint t = i;
        if (c >= NOC_LEVELS) {
            int l = (int)c - NOC_LEVELS;
            uint in = l == 0 ? NOC_INPUTS : NOC_HIDDEN;
            uint out = l == NOC_HIDDEN_LAYERS ? 1 : NOC_HIDDEN;
            if (within < in * out) t = off + m * stride + (within % out) * in + within / out;
        }
        PT[t] = p;
        return;
    }
}

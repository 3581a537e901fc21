// Batched training of G NeRF-MLP baselines: one step's launches of nerf_train_step (or its
// work-group shape) for every glyph, then model/adam.cl's adam_flat_step over the G models
// (NOC_CHUNKS gradient blocks each). The same samples, batch choice (model/batch_samples.cl),
// loss and chunk bookkeeping (model/train_chunk.cl) as the NOC's train_step, so the two differ in
// the model only; deterministic in the same way (chunk c of glyph g owns gradient block
// g * NOC_CHUNKS + c and adds its samples' terms in position order). Needs model/smooth_l1.cl,
// model/batch_samples.cl, model/train_chunk.cl, model/vector_sum.cl and baseline/nerf.cl before
// it.
//
// P: G models of NERF_PARAMS floats; Gr: G * NOC_CHUNKS blocks. pool and glyphs as train_step
// reads them; st: the step (its pixels unused: the baseline learns the SDF only),
// with the range [chunk_begin, chunk_end) of each chunk's positions this launch runs.

// The tile shape (CPUs): a work-item per (chunk, glyph), NDRange(NOC_CHUNKS, G) in work-groups
// of one, walking its positions in tiles of NOC_TILE samples.
__kernel void nerf_train_step(__global const float* P, __global float* Gr,
                              __global const float4* pool, __global const NocGlyphInfo* glyphs,
                              const NocTrainStep st, __global float* loss_out) {
    uint c = get_global_id(0), g = get_global_id(1);
    if (c >= NOC_CHUNKS) return;
    uint per = st.batch / NOC_CHUNKS;
    NocGlyphPool q = noc_glyph_pool(glyphs, g, st);
    uint gmodel = g * NOC_CHUNKS + c;
    if (q.nc + q.nn + q.nb == 0) {
        loss_out[gmodel] = 0.0f; // nothing to learn (a space); Adam leaves it as is
        return;
    }
    __global const float* W = P + (size_t)g * NERF_PARAMS;
    __global float* G = Gr + (size_t)gmodel * NERF_PARAMS;
    uint seed = noc_step_seed(q.seed, st.step);
    float loss = noc_chunk_loss_begin(loss_out, gmodel, st), inv_batch = 1.0f / (float)st.batch;
    for (uint s0 = c * per + st.chunk_begin; s0 < c * per + st.chunk_end; s0 += NOC_TILE) {
        float enc[NOC_TILE * NERF_INPUTS];
        float act[NERF_HIDDEN_LAYERS * NOC_TILE * NERF_HIDDEN];
        float out[NOC_TILE], target[NOC_TILE], dout[NOC_TILE];
        for (int t = 0; t < NOC_TILE; ++t) {
            float4 p = noc_batch_sample(pool, q.begin, q.nc, q.nn, q.nb, pool, 0u, 0u, seed,
                                        s0 + (uint)t, st.take_centres, st.take_near, 0u);
            target[t] = p.z;
            nerf_encode(p.xy, enc + t * NERF_INPUTS);
        }
        nerf_forward(W, enc, act, out);
        for (int t = 0; t < NOC_TILE; ++t)
            loss +=
                noc_train_loss(out[t], target[t], 0.0f, st.huber_beta, 1.0f, inv_batch, dout + t);
        nerf_backward(W, G, enc, act, dout);
    }
    loss_out[gmodel] = noc_chunk_loss_end(loss, st);
}

// The work-group shape (GPUs): a work-group per (chunk, glyph), NDRange(L * NOC_CHUNKS, G) in
// work-groups of L (any size the device allows), walking its positions in rounds of st.round
// samples (a multiple of NOC_TILE) that its work-items share. Each output unit and parameter
// gradient belongs to one work-item, which adds its samples' terms in position order, and every
// sum over units is the tile shape's float16 sum: the two shapes give bit-identical gradients.
//
// Scratch (__local, per round R): smp [R] the samples; enc [R][NERF_INPUTS]; act
// [NERF_HIDDEN_LAYERS][R][NERF_HIDDEN] the post-ReLU activations, each layer then its deltas;
// dout [R]; lsum [R] the samples' losses.
__kernel void nerf_train_step_group(__global const float* P, __global float* Gr,
                                    __global const float4* pool,
                                    __global const NocGlyphInfo* glyphs, const NocTrainStep st,
                                    __global float* loss_out, __local float4* smp,
                                    __local float* scratch) {
    const uint c = get_group_id(0), g = get_group_id(1);
    const uint lid = get_local_id(0), L = get_local_size(0), R = st.round;
    __local float* enc = scratch;
    __local float* act = enc + R * NERF_INPUTS;
    __local float* dout = act + NERF_HIDDEN_LAYERS * R * NERF_HIDDEN;
    __local float* lsum = dout + R;
    uint per = st.batch / NOC_CHUNKS;
    NocGlyphPool q = noc_glyph_pool(glyphs, g, st);
    uint gmodel = g * NOC_CHUNKS + c;
    if (q.nc + q.nn + q.nb == 0) { // the whole work-group leaves: no barrier is left waiting
        if (lid == 0) loss_out[gmodel] = 0.0f;
        return;
    }
    __global const float* W = P + (size_t)g * NERF_PARAMS;
    __global float* G = Gr + (size_t)gmodel * NERF_PARAMS;
    uint seed = noc_step_seed(q.seed, st.step);
    float loss = noc_chunk_loss_begin(loss_out, gmodel, st), inv_batch = 1.0f / (float)st.batch;
    for (uint r0 = st.chunk_begin; r0 < st.chunk_end; r0 += R) {
        const uint n = min(R, st.chunk_end - r0);
        for (uint s = lid; s < n; s += L) {
            float e[NERF_INPUTS];
            smp[s] = noc_batch_sample(pool, q.begin, q.nc, q.nn, q.nb, pool, 0u, 0u, seed,
                                      c * per + r0 + s, st.take_centres, st.take_near, 0u);
            nerf_encode(smp[s].xy, e);
            for (int k = 0; k < NERF_INPUTS; ++k)
                enc[s * NERF_INPUTS + k] = e[k];
        }
        barrier(CLK_LOCAL_MEM_FENCE);
        // Hidden layers, a (sample, unit) per work-item step: the bias, then the rows of the
        // predecessor's output, then at the skip layer the encoding's rows, as nerf_forward.
        for (int l = 0; l < NERF_HIDDEN_LAYERS; ++l) {
            __global const float* Wl = W + nerf_layer_offset(l);
            __global const float* B = Wl + nerf_layer_in(l) * NERF_HIDDEN;
            // (layer 0 reads the encoding: no pointer before act is formed)
            __local const float* a = l == 0 ? enc : act + (l - 1) * R * NERF_HIDDEN;
            __local float* o = act + l * R * NERF_HIDDEN;
            for (uint e = lid; e < n * NERF_HIDDEN; e += L) {
                uint s = e / NERF_HIDDEN, j = e % NERF_HIDDEN;
                float acc = B[j];
                if (l == 0) {
                    for (int k = 0; k < NERF_INPUTS; ++k)
                        acc = fma(enc[s * NERF_INPUTS + k], Wl[k * NERF_HIDDEN + j], acc);
                } else {
                    for (int k = 0; k < NERF_HIDDEN; ++k)
                        acc = fma(a[s * NERF_HIDDEN + k], Wl[k * NERF_HIDDEN + j], acc);
                    if (l == NERF_SKIP)
                        for (int k = 0; k < NERF_INPUTS; ++k)
                            acc = fma(enc[s * NERF_INPUTS + k],
                                      Wl[(NERF_HIDDEN + k) * NERF_HIDDEN + j], acc);
                }
                o[s * NERF_HIDDEN + j] = fmax(acc, 0.0f);
            }
            barrier(CLK_LOCAL_MEM_FENCE);
        }
        // The output and each sample's loss.
        __local float* last = act + (NERF_HIDDEN_LAYERS - 1) * R * NERF_HIDDEN;
        __global const float* Wo = W + nerf_layer_offset(NERF_HIDDEN_LAYERS);
        for (uint s = lid; s < n; s += L) {
            float16 sum = (float16)(0.0f);
            for (int v = 0; v < NERF_NV; ++v)
                sum = fma(vload16(v, last + s * NERF_HIDDEN), vload16(v, Wo), sum);
            float d;
            lsum[s] = noc_train_loss(noc_hsum16(sum) + Wo[NERF_HIDDEN], smp[s].z, 0.0f,
                                     st.huber_beta, 1.0f, inv_batch, &d);
            dout[s] = d;
        }
        barrier(CLK_LOCAL_MEM_FENCE);
        __global float* GWo = G + nerf_layer_offset(NERF_HIDDEN_LAYERS);
        if (lid == 0) {
            for (uint s = 0; s < n; ++s)
                loss += lsum[s];
            // The output bias: the tile shape adds each tile's sum.
            float gb = GWo[NERF_HIDDEN];
            for (uint t0 = 0; t0 < n; t0 += NOC_TILE) {
                float db = 0.0f;
                for (uint t = t0; t < t0 + NOC_TILE && t < n; ++t)
                    db += dout[t];
                gb += db;
            }
            GWo[NERF_HIDDEN] = gb;
        }
        // Output weights, and the last hidden layer's deltas in place of its activations.
        for (uint j = lid; j < NERF_HIDDEN; j += L) {
            float gw = GWo[j], wj = Wo[j];
            for (uint s = 0; s < n; ++s) {
                float at = last[s * NERF_HIDDEN + j];
                gw = fma(dout[s], at, gw);
                last[s * NERF_HIDDEN + j] = at > 0.0f ? wj * dout[s] : 0.0f;
            }
            GWo[j] = gw;
        }
        barrier(CLK_LOCAL_MEM_FENCE);
        // Hidden layers backward: layer l's deltas are in act[l].
        for (int l = NERF_HIDDEN_LAYERS - 1; l >= 0; --l) {
            const int in = nerf_layer_in(l);
            __global const float* Wl = W + nerf_layer_offset(l);
            __global float* GW = G + nerf_layer_offset(l);
            __global float* GB = GW + in * NERF_HIDDEN;
            __local float* a = l == 0 ? enc : act + (l - 1) * R * NERF_HIDDEN;
            __local const float* d = act + l * R * NERF_HIDDEN;
            for (uint j = lid; j < NERF_HIDDEN; j += L) {
                float gb = GB[j];
                for (uint s = 0; s < n; ++s)
                    gb += d[s * NERF_HIDDEN + j];
                GB[j] = gb;
            }
            // Weight rows k: the predecessor's output (or the encoding at layer 0), then at the
            // skip layer the encoding.
            for (uint e = lid; e < (uint)in * NERF_HIDDEN; e += L) {
                uint k = e / NERF_HIDDEN, j = e % NERF_HIDDEN;
                float gw = GW[e];
                if (l == 0)
                    for (uint s = 0; s < n; ++s)
                        gw = fma(enc[s * NERF_INPUTS + k], d[s * NERF_HIDDEN + j], gw);
                else if (k < NERF_HIDDEN)
                    for (uint s = 0; s < n; ++s)
                        gw = fma(a[s * NERF_HIDDEN + k], d[s * NERF_HIDDEN + j], gw);
                else
                    for (uint s = 0; s < n; ++s)
                        gw =
                            fma(enc[s * NERF_INPUTS + k - NERF_HIDDEN], d[s * NERF_HIDDEN + j], gw);
                GW[e] = gw;
            }
            barrier(CLK_LOCAL_MEM_FENCE); // every read of a is done before it is overwritten
            if (l > 0) {
                // Into the predecessor's output, through its ReLU, in nerf_backward's vector
                // order (the encoding's part of a skip input needs no gradient).
                for (uint e = lid; e < n * NERF_HIDDEN; e += L) {
                    uint s = e / NERF_HIDDEN, k = e % NERF_HIDDEN;
                    float16 acc = (float16)(0.0f);
                    for (int v = 0; v < NERF_NV; ++v)
                        acc = fma(vload16(v, Wl + k * NERF_HIDDEN), vload16(v, d + s * NERF_HIDDEN),
                                  acc);
                    a[s * NERF_HIDDEN + k] = a[s * NERF_HIDDEN + k] > 0.0f ? noc_hsum16(acc) : 0.0f;
                }
                barrier(CLK_LOCAL_MEM_FENCE);
            }
        }
    }
    if (lid == 0) loss_out[gmodel] = noc_chunk_loss_end(loss, st);
}

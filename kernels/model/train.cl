// Batched training of G NOC models (docs/design.md, "Training"): one train_step launch serves
// every glyph, then one adam_step launch. Requires model/smooth_l1.cl, model/adam.cl,
// model/batch_samples.cl and model/model.cl before it.
//
// Determinism without float atomics: work-item (chunk c, glyph g) owns the gradient block
// g * NOC_CHUNKS + c of a gradient buffer laid out like the parameters (CBL with
// G * NOC_CHUNKS models), accumulating its samples in a fixed order; adam_step sums the
// NOC_CHUNKS blocks of a glyph in a fixed order and zeroes them for the next step. A glyph's
// result therefore does not depend on which other glyphs train beside it.

// pool: float4 (x, y, target sdf, unused) per sample, positions in the unit square.
// pool_info per glyph: begin, n_centres, n_near, n_band (the three sections, in order).
// pixels: the image phase's samples (docs/design.md, "Image-space training"), float4 (x, y,
// target coverage, slope) per pixel centre, where slope = 2 r k turns the network's normalised
// output into the pixel's opacity clamp(slope (out - 0.5) + 0.5, 0, 1) at k pixels per texel,
// or (x, y, target sdf, -weight) for a texel centre near the outline, an SDF sample of that weight;
// pixel_info per glyph: begin, count. Batch positions [take_centres + take_near, ... +
// take_pixels) take pixels, with the image loss weighted by image_weight; take_pixels = 0 is
// the SDF training alone.
__kernel void train_step(__global const float* P, __global const float* PT,
                         __global const uint* dir, __global float* Gr, __global const uint* gdir,
                         __global const float4* pool, __global const uint* pool_info,
                         __global const float4* pixels, __global const uint* pixel_info,
                         __global const uint* glyph_seed, uint step, uint batch, float huber_beta,
                         uint take_centres, uint take_near, uint take_pixels, float image_weight,
                         __global float* loss_out) {
    uint c = get_global_id(0);
    uint g = get_global_id(1);
    if (c >= NOC_CHUNKS) return;
    uint per = batch / NOC_CHUNKS;
    uint begin = pool_info[4 * g], nc = pool_info[4 * g + 1], nn = pool_info[4 * g + 2],
         nb = pool_info[4 * g + 3];
    uint pbegin = 0, np = 0;
    if (take_pixels > 0) {
        pbegin = pixel_info[2 * g];
        np = pixel_info[2 * g + 1];
    }
    uint gmodel = g * NOC_CHUNKS + c;
    if (nc + nn + nb == 0) {
        // A glyph without band texels (a space, a degenerate outline): nothing to learn, and
        // nothing of the pool is its own. Its gradient blocks stay zero; Adam leaves it as is.
        loss_out[gmodel] = 0.0f;
        return;
    }
    uint seed = noc_step_seed(glyph_seed[g], step);
    float loss = 0.0f;
    float inv_batch = 1.0f / (float)batch;
    uint level_off[NOC_LEVELS], glevel_off[NOC_LEVELS];
    noc_level_offsets(dir, g, level_off);
    noc_level_offsets(gdir, gmodel, glevel_off);
    for (uint s0 = c * per; s0 < (c + 1) * per; s0 += NOC_TILE) {
        uint cidx[NOC_TILE][NOC_CELLS];
        float cw[NOC_TILE][NOC_CELLS];
        float target[NOC_TILE], slope[NOC_TILE];
        float x[NOC_TILE * NOC_INPUTS];
        float act[NOC_HIDDEN_LAYERS * NOC_TILE * NOC_HIDDEN];
        float out[NOC_TILE], dout[NOC_TILE], dx[NOC_TILE * NOC_INPUTS];
        for (int t = 0; t < NOC_TILE; ++t) {
            float4 p = noc_batch_sample(pool, begin, nc, nn, nb, pixels, pbegin, np, seed,
                                        s0 + (uint)t, take_centres, take_near, take_pixels);
            target[t] = p.z;
            slope[t] = p.w;
            noc_cells(p.xy, cidx[t], cw[t]);
            noc_encode_cells(P, level_off, cidx[t], cw[t], x + t * NOC_INPUTS);
        }
        noc_mlp_forward(P, dir, g, x, act, out);
        for (int t = 0; t < NOC_TILE; ++t) {
            float gr;
            if (slope[t] > 0.0f) {
                // A pixel: its opacity against the target coverage; the clamp passes no gradient
                // where it saturates.
                float o = slope[t] * (out[t] - 0.5f) + 0.5f;
                float inside = o > 0.0f && o < 1.0f ? 1.0f : 0.0f;
                loss +=
                    image_weight * noc_smooth_l1(clamp(o, 0.0f, 1.0f) - target[t], huber_beta, &gr);
                dout[t] = image_weight * gr * slope[t] * inside * inv_batch;
            } else {
                // An SDF sample; the image phase's texel centres at the outline carry a weight
                // as a negative slope.
                float w = slope[t] < 0.0f ? -slope[t] : 1.0f;
                loss += w * noc_smooth_l1(out[t] - target[t], huber_beta, &gr);
                dout[t] = w * gr * inv_batch;
            }
        }
        noc_mlp_backward(P, PT, dir, g, Gr, gdir, gmodel, x, act, dout, dx);
        for (int t = 0; t < NOC_TILE; ++t)
            noc_encode_backward_cells(Gr, glevel_off, cidx[t], cw[t], dx + t * NOC_INPUTS);
    }
    loss_out[gmodel] = loss * inv_batch;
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

// Batched training of G NeRF-MLP baselines: one nerf_train_step launch for every glyph, then
// model/adam.cl's adam_flat_step over the G models (NOC_CHUNKS gradient blocks each). The same
// samples, batch choice (model/batch_samples.cl) and loss (model/smooth_l1.cl) as the NOC's
// train_step, so the two differ in the model only; deterministic in the same way (work-item
// (chunk c, glyph g) owns gradient block g * NOC_CHUNKS + c). Needs model/smooth_l1.cl,
// model/batch_samples.cl, model/vector_sum.cl and baseline/nerf.cl before it.
//
// P: G models of NERF_PARAMS floats; Gr: G * NOC_CHUNKS blocks. pool, pool_info and glyph_seed
// as train_step reads them.
__kernel void nerf_train_step(__global const float* P, __global float* Gr,
                              __global const float4* pool, __global const uint* pool_info,
                              __global const uint* glyph_seed, uint step, uint batch,
                              float huber_beta, uint take_centres, uint take_near,
                              __global float* loss_out) {
    uint c = get_global_id(0), g = get_global_id(1);
    if (c >= NOC_CHUNKS) return;
    uint per = batch / NOC_CHUNKS;
    uint begin = pool_info[4 * g], nc = pool_info[4 * g + 1], nn = pool_info[4 * g + 2],
         nb = pool_info[4 * g + 3];
    uint gmodel = g * NOC_CHUNKS + c;
    if (nc + nn + nb == 0) {
        loss_out[gmodel] = 0.0f; // nothing to learn (a space); Adam leaves it as is
        return;
    }
    __global const float* W = P + (size_t)g * NERF_PARAMS;
    __global float* G = Gr + (size_t)gmodel * NERF_PARAMS;
    uint seed = noc_step_seed(glyph_seed[g], step);
    float loss = 0.0f, inv_batch = 1.0f / (float)batch;
    for (uint s0 = c * per; s0 < (c + 1) * per; s0 += NOC_TILE) {
        float enc[NOC_TILE * NERF_INPUTS];
        float act[NERF_HIDDEN_LAYERS * NOC_TILE * NERF_HIDDEN];
        float out[NOC_TILE], target[NOC_TILE], dout[NOC_TILE];
        for (int t = 0; t < NOC_TILE; ++t) {
            float4 p = noc_batch_sample(pool, begin, nc, nn, nb, pool, 0u, 0u, seed, s0 + (uint)t,
                                        take_centres, take_near, 0u);
            target[t] = p.z;
            nerf_encode(p.xy, enc + t * NERF_INPUTS);
        }
        nerf_forward(W, enc, act, out);
        for (int t = 0; t < NOC_TILE; ++t) {
            float gr;
            loss += noc_smooth_l1(out[t] - target[t], huber_beta, &gr);
            dout[t] = gr * inv_batch;
        }
        nerf_backward(W, G, enc, act, dout);
    }
    loss_out[gmodel] = loss * inv_batch;
}

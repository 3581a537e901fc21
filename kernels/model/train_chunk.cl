// What every trainer's step kernel does alike, whatever its model (model/train.cl's NOC,
// baseline/nerf_train.cl's NeRF MLP): a sample's loss, a glyph's sections of the sample pool,
// and a chunk's loss carried between the launches of one step. Shared so that the trainers and
// both launch shapes compute the same numbers. Requires model/smooth_l1.cl before it.

// One sample's loss and d(loss)/d(output), shared by both launch shapes so that they compute
// the same numbers. A pixel (slope > 0): its opacity clamp(slope (out - 0.5) + 0.5, 0, 1) against
// the target coverage, weighted by image_weight; the clamp passes no gradient where it saturates.
// Otherwise an SDF sample; the image phase's texel centres at the outline carry a weight as a
// negative slope.
__attribute__((always_inline)) float noc_train_loss(float out, float target, float slope,
                                                    float huber_beta, float image_weight,
                                                    float inv_batch, float* dout) {
    float gr;
    if (slope > 0.0f) {
        float o = slope * (out - 0.5f) + 0.5f;
        float inside = o > 0.0f && o < 1.0f ? 1.0f : 0.0f;
        float l = image_weight * noc_smooth_l1(clamp(o, 0.0f, 1.0f) - target, huber_beta, &gr);
        *dout = image_weight * gr * slope * inside * inv_batch;
        return l;
    }
    float w = slope < 0.0f ? -slope : 1.0f;
    float l = w * noc_smooth_l1(out - target, huber_beta, &gr);
    *dout = w * gr * inv_batch;
    return l;
}

// The loss a chunk reports: loss_out holds the running sum between the launches of one step and
// the sum over the batch at its end.
__attribute__((always_inline)) float noc_chunk_loss_begin(__global const float* loss_out,
                                                          uint gmodel, NocTrainStep st) {
    return st.chunk_begin == 0 ? 0.0f : loss_out[gmodel];
}
__attribute__((always_inline)) float noc_chunk_loss_end(float loss, NocTrainStep st) {
    return st.chunk_end == st.batch / NOC_CHUNKS ? loss * (1.0f / (float)st.batch) : loss;
}

// Glyph g's sections of the sample pool (begin, centres, near, band), of the image phase's
// pixels (begin, count; none outside the image phase) and its seed, from its NocGlyphInfo.
typedef struct {
    uint begin, nc, nn, nb, pbegin, np, seed;
} NocGlyphPool;

__attribute__((always_inline)) NocGlyphPool noc_glyph_pool(__global const NocGlyphInfo* info,
                                                           uint g, NocTrainStep st) {
    const NocGlyphInfo i = info[g];
    NocGlyphPool q;
    q.begin = i.begin;
    q.nc = i.n_centres;
    q.nn = i.n_near;
    q.nb = i.n_band;
    q.pbegin = 0;
    q.np = 0;
    if (st.take_pixels > 0) {
        q.pbegin = i.pixel_begin;
        q.np = i.n_pixels;
    }
    q.seed = i.seed;
    return q;
}

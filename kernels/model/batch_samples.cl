// Which training sample each batch position takes: shared by the NOC's train_step
// (model/train.cl) and the NeRF-MLP baseline's (baseline/nerf_train.cl), so both learn from the
// same samples in the same proportions. Needs no model configuration. Twin: train_hash and
// train_sample_index in src/noc/model/train_reference.cpp.

__attribute__((always_inline)) uint noc_hash(uint x) {
    x ^= x >> 16;
    x *= NOC_HASH_MUL1;
    x ^= x >> 15;
    x *= NOC_HASH_MUL2;
    x ^= x >> 16;
    return x;
}

// The per-step seed of a glyph: its seed mixed with the step number.
__attribute__((always_inline)) uint noc_step_seed(uint glyph_seed, uint step) {
    return glyph_seed ^ noc_hash(step * NOC_STEP_MUL + NOC_STEP_ADD);
}

// Batch position s of a step (seed from noc_step_seed): the glyph's pool holds nc centres, nn
// near points and nb band points from `begin`, in that order; `pixels` holds the image phase's np
// samples from pbegin. The batch is split in fixed proportions between the sections.
__attribute__((always_inline)) float4
noc_batch_sample(__global const float4* pool, uint begin, uint nc, uint nn, uint nb,
                 __global const float4* pixels, uint pbegin, uint np, uint seed, uint s,
                 uint take_centres, uint take_near, uint take_pixels) {
    uint r = noc_hash(seed ^ noc_hash(s));
    if (s < take_centres && nc > 0) return pool[begin + r % nc];
    if (s < take_centres + take_near && nn > 0) return pool[begin + nc + r % nn];
    if (s < take_centres + take_near + take_pixels && np > 0) return pixels[pbegin + r % np];
    return pool[begin + (nb > 0 ? nc + nn + r % nb : r % max(nc + nn, 1u))];
}

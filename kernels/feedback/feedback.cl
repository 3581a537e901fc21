// The losses and the texel update of image feedback (docs/design.md, "Edit feedback"). Requires
// model/smooth_l1.cl before it. Twins: src/noc/feedback/feedback_losses.cpp.

// Smooth L1 between a and b over rows of `width` values (images top row first, or the texels of
// several textures back to back): one work-item per row sums its row in order (a deterministic
// loss without atomics) and writes d(scale * loss)/d(a) into grad, or adds it when accumulate.
// Global: rows.
__kernel void smooth_l1_rows(__global const float* a, __global const float* b, uint width,
                             uint rows, float beta, float scale, uint accumulate,
                             __global float* grad, __global float* row_loss) {
    uint r = get_global_id(0);
    if (r >= rows) return;
    float sum = 0.0f;
    for (uint x = 0; x < width; ++x) {
        size_t i = (size_t)r * width + x;
        float g;
        sum += noc_smooth_l1(a[i] - b[i], beta, &g);
        grad[i] = accumulate ? grad[i] + scale * g : scale * g;
    }
    row_loss[r] = scale * sum;
}

// Adam on texels themselves (the `texture` mode of an edit: immediate, not persistent), kept in
// [0, 1] like every texture of the pool. Needs model/adam.cl before it.
__kernel void texel_adam(__global float* tex, __global float* m, __global float* v,
                         __global const float* grad, uint n, const NocAdamStep s) {
    uint i = get_global_id(0);
    if (i >= n) return;
    tex[i] = clamp(noc_adam_update(tex[i], grad[i], m + i, v + i, s), 0.0f, 1.0f);
}

// A texture held to its valid-region mask as batch-fused inference writes it: band texels keep
// their value, interior ones 1, exterior ones 0 (gradient = 0: only band texels pass it on,
// the others are not the network's). Global: n.
__kernel void mask_texels(__global float* tex, __global const uchar* masks, uint n, uint gradient) {
    uint i = get_global_id(0);
    if (i >= n) return;
    uchar m = masks[i];
    if (m != NOC_MASK_BAND) tex[i] = !gradient && m == NOC_MASK_INTERIOR ? 1.0f : 0.0f;
}

// Thin kernels exposing the model's functions one by one, so tests can compare each with its
// C++ twin. Requires noc_model.cl before it. One work-item per tile of NOC_TILE samples of
// model `model`; inputs and outputs are flat arrays indexed by sample.
__kernel void test_encode(__global const float* P, __global const uint* dir, uint model,
                          __global const float2* pos, uint n, __global float* enc) {
    uint i = get_global_id(0);
    if (i >= n) return;
    float e[NOC_INPUTS];
    noc_encode(P, dir, model, pos[i], e);
    for (int k = 0; k < NOC_INPUTS; ++k)
        enc[i * NOC_INPUTS + k] = e[k];
}

// Sequential over samples (one work-item): scatters denc into gradient model 0.
__kernel void test_encode_backward(__global float* Gr, __global const uint* gdir,
                                   __global const float2* pos, __global const float* denc, uint n) {
    if (get_global_id(0) != 0) return;
    for (uint i = 0; i < n; ++i) {
        float d[NOC_INPUTS];
        for (int k = 0; k < NOC_INPUTS; ++k)
            d[k] = denc[i * NOC_INPUTS + k];
        noc_encode_backward(Gr, gdir, 0, pos[i], d);
    }
}

// n must be a multiple of NOC_TILE; one work-item per tile.
__kernel void test_mlp_forward(__global const float* P, __global const uint* dir, uint model,
                               __global const float* x, __global float* y) {
    uint tile = get_global_id(0);
    float xs[NOC_TILE * NOC_INPUTS];
    float act[NOC_HIDDEN_LAYERS * NOC_TILE * NOC_HIDDEN];
    float o[NOC_TILE];
    for (int i = 0; i < NOC_TILE * NOC_INPUTS; ++i)
        xs[i] = x[tile * NOC_TILE * NOC_INPUTS + i];
    noc_mlp_forward(P, dir, model, xs, act, o);
    for (int t = 0; t < NOC_TILE; ++t)
        y[tile * NOC_TILE + t] = o[t];
}

// Sequential over tiles [first, first + tiles) (one work-item): accumulates weight gradients
// into gradient model 0 and writes d(loss)/d(x) for upstream gradients dy. Tests launch it once
// per tile, in order: the same sums, and each work-item's loops stay short enough for a device
// with a loop limit (src/noc/runtime/loop_limit.hpp).
// PT: P with transposed layer weights (CacheBufferLayout::transposed_weights).
__kernel void test_mlp_backward(__global const float* P, __global const float* PT,
                                __global const uint* dir, uint model, __global float* Gr,
                                __global const uint* gdir, __global const float* x,
                                __global const float* dy, uint first, uint tiles,
                                __global float* dx) {
    if (get_global_id(0) != 0) return;
    for (uint tile = first; tile < first + tiles; ++tile) {
        float xs[NOC_TILE * NOC_INPUTS];
        float act[NOC_HIDDEN_LAYERS * NOC_TILE * NOC_HIDDEN];
        float o[NOC_TILE], d[NOC_TILE], dxs[NOC_TILE * NOC_INPUTS];
        for (int i = 0; i < NOC_TILE * NOC_INPUTS; ++i)
            xs[i] = x[tile * NOC_TILE * NOC_INPUTS + i];
        for (int t = 0; t < NOC_TILE; ++t)
            d[t] = dy[tile * NOC_TILE + t];
        noc_mlp_forward(P, dir, model, xs, act, o);
        noc_mlp_backward(P, PT, dir, model, Gr, gdir, 0, xs, act, d, dxs);
        for (int i = 0; i < NOC_TILE * NOC_INPUTS; ++i)
            dx[tile * NOC_TILE * NOC_INPUTS + i] = dxs[i];
    }
}

__kernel void test_smooth_l1(__global const float* e, float beta, uint n, __global float* loss,
                             __global float* grad) {
    uint i = get_global_id(0);
    if (i >= n) return;
    float g;
    loss[i] = noc_smooth_l1(e[i], beta, &g);
    grad[i] = g;
}

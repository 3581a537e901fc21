// Thin kernels exposing the NeRF-MLP baseline's functions (kernels/baseline/nerf.cl) so tests
// can compare them with their C++ twins. pos: float2 per sample; n a multiple of NOC_TILE.

// One work-item per tile: the encodings [n][NERF_INPUTS] and outputs [n] of model `model`.
__kernel void test_nerf_forward(__global const float* P, uint model, __global const float2* pos,
                                __global float* enc_out, __global float* out) {
    uint tile = get_global_id(0);
    float enc[NOC_TILE * NERF_INPUTS];
    float act[NERF_HIDDEN_LAYERS * NOC_TILE * NERF_HIDDEN];
    float o[NOC_TILE];
    for (int t = 0; t < NOC_TILE; ++t)
        nerf_encode(pos[tile * NOC_TILE + t], enc + t * NERF_INPUTS);
    nerf_forward(P + (size_t)model * NERF_PARAMS, enc, act, o);
    for (int i = 0; i < NOC_TILE * NERF_INPUTS; ++i)
        enc_out[tile * NOC_TILE * NERF_INPUTS + i] = enc[i];
    for (int t = 0; t < NOC_TILE; ++t)
        out[tile * NOC_TILE + t] = o[t];
}

// One work-item, sequential over tiles [first, first + tiles): d(sum dout * out)/d(params)
// added into Gr (one model). Tests launch it once per tile, in order: the same sums, and each
// work-item's loops stay short enough for a device with a loop limit
// (src/noc/runtime/loop_limit.hpp).
__kernel void test_nerf_backward(__global const float* P, uint model, __global const float2* pos,
                                 __global const float* dout, uint first, uint tiles,
                                 __global float* Gr) {
    if (get_global_id(0) != 0) return;
    for (uint tile = first; tile < first + tiles; ++tile) {
        float enc[NOC_TILE * NERF_INPUTS];
        float act[NERF_HIDDEN_LAYERS * NOC_TILE * NERF_HIDDEN];
        float o[NOC_TILE], d[NOC_TILE];
        for (int t = 0; t < NOC_TILE; ++t) {
            nerf_encode(pos[tile * NOC_TILE + t], enc + t * NERF_INPUTS);
            d[t] = dout[tile * NOC_TILE + t];
        }
        __global const float* W = P + (size_t)model * NERF_PARAMS;
        nerf_forward(W, enc, act, o);
        nerf_backward(W, Gr, enc, act, d);
    }
}

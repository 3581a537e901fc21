// Microbenchmarks of the device limits the benchmarks compare themselves with.
// Measures the device's FMA throughput: 8 independent float16 FMA chains per work-item
// (the shape that vectorises on PoCL), `iters` steps each. 256 FLOP per step.
__kernel void peak_fma(uint iters, float a, float b, __global float* out) {
    float16 c0 = (float16)(get_global_id(0) * 1e-7f), c1 = c0 + 1.0f, c2 = c0 + 2.0f,
            c3 = c0 + 3.0f;
    float16 c4 = c0 + 4.0f, c5 = c0 + 5.0f, c6 = c0 + 6.0f, c7 = c0 + 7.0f;
    float16 va = (float16)(a), vb = (float16)(b);
    for (uint i = 0; i < iters; ++i) {
        c0 = fma(c0, va, vb);
        c1 = fma(c1, va, vb);
        c2 = fma(c2, va, vb);
        c3 = fma(c3, va, vb);
        c4 = fma(c4, va, vb);
        c5 = fma(c5, va, vb);
        c6 = fma(c6, va, vb);
        c7 = fma(c7, va, vb);
    }
    float16 s = c0 + c1 + c2 + c3 + c4 + c5 + c6 + c7;
    out[get_global_id(0)] = s.s0 + s.s1 + s.sf;
}

// Measures streaming bandwidth: one float16 (64 bytes) read and written per work-item, no loop,
// so it is coalesced on GPUs and vectorised across work-items on PoCL.
__kernel void copy_stream(__global const float16* src, __global float16* dst) {
    size_t j = get_global_id(0);
    dst[j] = src[j];
}

// The NeRF-MLP baseline (docs/design.md, "Baselines") as inline functions shared by its training
// and rendering kernels: the frequency encoding of a point of the unit square and the ReLU MLP
// with a skip layer, forward and backward over a tile of NOC_TILE samples, vectorised along the
// hidden units with float16 as the NOC's MLP is. Twin: src/noc/baseline/nerf_reference.cpp.
//
// Built with NerfConfig::to_defines(): NERF_FREQUENCIES, NERF_INPUTS, NERF_HIDDEN,
// NERF_HIDDEN_LAYERS, NERF_SKIP, NERF_PARAMS. One model is NERF_PARAMS floats: layer by layer,
// weights [in][out], then out biases. Needs model/vector_sum.cl before it.

#define NERF_NV (NERF_HIDDEN / 16)

__attribute__((always_inline)) int nerf_layer_in(int l) {
    return l == 0 ? NERF_INPUTS : (l == NERF_SKIP ? NERF_HIDDEN + NERF_INPUTS : NERF_HIDDEN);
}

// Where layer l starts within a model (every layer before the output one has NERF_HIDDEN
// outputs).
__attribute__((always_inline)) uint nerf_layer_offset(int l) {
    uint o = 0;
    for (int i = 0; i < l; ++i)
        o += (uint)((nerf_layer_in(i) + 1) * NERF_HIDDEN);
    return o;
}

// gamma(pos): pos mapped to [-1, 1]^2, then sin and cos of 2^k pi p per coordinate. The octaves
// come from the first by the double-angle formulas (a few ulp more error per octave than sin and
// cos of each, at a fraction of the cost).
__attribute__((always_inline)) void nerf_encode(float2 p01, float* e) {
    float2 p = 2.0f * p01 - 1.0f;
    e[0] = p.x;
    e[1] = p.y;
    float2 c;
    float2 s = sincos(M_PI_F * p, &c);
    for (int k = 0; k < NERF_FREQUENCIES; ++k) {
        e[2 + 4 * k] = s.x;
        e[3 + 4 * k] = c.x;
        e[4 + 4 * k] = s.y;
        e[5 + 4 * k] = c.y;
        float2 s2 = 2.0f * s * c;
        c = 1.0f - 2.0f * s * s;
        s = s2;
    }
}

// acc[t][:] += sum over rows k < rows of src[t * stride + k] * W[k][:]: a tile's inputs against
// rows of a layer's weights.
__attribute__((always_inline)) void nerf_rows(__global const float* W, int rows, const float* src,
                                              int stride, float16 acc[NOC_TILE][NERF_NV]) {
    for (int k = 0; k < rows; ++k)
#pragma unroll
        for (int v = 0; v < NERF_NV; ++v) {
            float16 w = vload16(v, W + k * NERF_HIDDEN);
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
                acc[t][v] = fma((float16)(src[t * stride + k]), w, acc[t][v]);
        }
}

// G[k][:] += sum over t of src[t * stride + k] * d[t][:] for rows k < rows: the weight gradients
// of those rows.
__attribute__((always_inline)) void nerf_rows_grad(__global float* G, int rows, const float* src,
                                                   int stride, float16 d[NOC_TILE][NERF_NV]) {
    for (int k = 0; k < rows; ++k)
#pragma unroll
        for (int v = 0; v < NERF_NV; ++v) {
            float16 g = vload16(v, G + k * NERF_HIDDEN);
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
                g = fma((float16)(src[t * stride + k]), d[t][v], g);
            vstore16(g, v, G + k * NERF_HIDDEN);
        }
}

// Forward over a tile of model W. enc: [NOC_TILE][NERF_INPUTS]; act: post-ReLU outputs
// [NERF_HIDDEN_LAYERS][NOC_TILE][NERF_HIDDEN]; out [NOC_TILE]. A layer's input is the encoding
// (layer 0) or its predecessor's output, then the encoding again at the skip layer.
__attribute__((always_inline)) void nerf_forward(__global const float* W, const float* enc,
                                                 float* act, float* out) {
#pragma unroll
    for (int l = 0; l < NERF_HIDDEN_LAYERS; ++l) {
        int in = nerf_layer_in(l);
        __global const float* Wl = W + nerf_layer_offset(l);
        __global const float* B = Wl + in * NERF_HIDDEN;
        float16 acc[NOC_TILE][NERF_NV];
#pragma unroll
        for (int v = 0; v < NERF_NV; ++v) {
            float16 b = vload16(v, B);
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
                acc[t][v] = b;
        }
        if (l == 0) {
            nerf_rows(Wl, NERF_INPUTS, enc, NERF_INPUTS, acc);
        } else {
            nerf_rows(Wl, NERF_HIDDEN, act + (l - 1) * NOC_TILE * NERF_HIDDEN, NERF_HIDDEN, acc);
            if (l == NERF_SKIP)
                nerf_rows(Wl + NERF_HIDDEN * NERF_HIDDEN, NERF_INPUTS, enc, NERF_INPUTS, acc);
        }
#pragma unroll
        for (int t = 0; t < NOC_TILE; ++t)
#pragma unroll
            for (int v = 0; v < NERF_NV; ++v)
                vstore16(fmax(acc[t][v], (float16)(0.0f)), v,
                         act + (l * NOC_TILE + t) * NERF_HIDDEN);
    }
    __global const float* Wo = W + nerf_layer_offset(NERF_HIDDEN_LAYERS);
    const float* a = act + (NERF_HIDDEN_LAYERS - 1) * NOC_TILE * NERF_HIDDEN;
#pragma unroll
    for (int t = 0; t < NOC_TILE; ++t) {
        float16 s = (float16)(0.0f);
#pragma unroll
        for (int v = 0; v < NERF_NV; ++v)
            s = fma(vload16(v, a + t * NERF_HIDDEN), vload16(v, Wo), s);
        out[t] = noc_hsum16(s) + Wo[NERF_HIDDEN];
    }
}

// Backward over a tile: dout [NOC_TILE] is d(loss)/d(output); the parameter gradients are added
// into the model-sized block Gr, which this work-item owns.
__attribute__((always_inline)) void nerf_backward(__global const float* W, __global float* Gr,
                                                  const float* enc, const float* act,
                                                  const float* dout) {
    float16 d[NOC_TILE][NERF_NV];
    float scratch[NOC_TILE * NERF_HIDDEN];
    {
        // Output layer: weights [NERF_HIDDEN][1], bias [1].
        uint off = nerf_layer_offset(NERF_HIDDEN_LAYERS);
        __global const float* Wo = W + off;
        __global float* GWo = Gr + off;
        const float* a = act + (NERF_HIDDEN_LAYERS - 1) * NOC_TILE * NERF_HIDDEN;
        float db = 0.0f;
#pragma unroll
        for (int t = 0; t < NOC_TILE; ++t)
            db += dout[t];
#pragma unroll
        for (int v = 0; v < NERF_NV; ++v) {
            float16 w = vload16(v, Wo);
            float16 g = vload16(v, GWo);
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t) {
                float16 at = vload16(v, a + t * NERF_HIDDEN);
                g = fma((float16)(dout[t]), at, g);
                d[t][v] = select((float16)(0.0f), w * dout[t], isgreater(at, (float16)(0.0f)));
            }
            vstore16(g, v, GWo);
        }
        GWo[NERF_HIDDEN] += db;
    }
#pragma unroll
    for (int l = NERF_HIDDEN_LAYERS - 1; l >= 0; --l) {
        int in = nerf_layer_in(l);
        uint off = nerf_layer_offset(l);
        __global const float* Wl = W + off;
        __global float* GW = Gr + off;
        __global float* GB = GW + in * NERF_HIDDEN;
#pragma unroll
        for (int v = 0; v < NERF_NV; ++v) {
            float16 g = vload16(v, GB);
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
                g += d[t][v];
            vstore16(g, v, GB);
        }
        if (l == 0) {
            nerf_rows_grad(GW, NERF_INPUTS, enc, NERF_INPUTS, d);
            break;
        }
        nerf_rows_grad(GW, NERF_HIDDEN, act + (l - 1) * NOC_TILE * NERF_HIDDEN, NERF_HIDDEN, d);
        if (l == NERF_SKIP)
            nerf_rows_grad(GW + NERF_HIDDEN * NERF_HIDDEN, NERF_INPUTS, enc, NERF_INPUTS, d);
        // Into the predecessor's output, through its ReLU (the encoding's part of a skip input
        // has no parameters and needs no gradient).
        const float* a = act + (l - 1) * NOC_TILE * NERF_HIDDEN;
        for (int k = 0; k < NERF_HIDDEN; ++k) {
            float16 s[NOC_TILE];
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
                s[t] = (float16)(0.0f);
#pragma unroll
            for (int v = 0; v < NERF_NV; ++v) {
                float16 w = vload16(v, Wl + k * NERF_HIDDEN);
#pragma unroll
                for (int t = 0; t < NOC_TILE; ++t)
                    s[t] = fma(w, d[t][v], s[t]);
            }
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
                scratch[t * NERF_HIDDEN + k] =
                    a[t * NERF_HIDDEN + k] > 0.0f ? noc_hsum16(s[t]) : 0.0f;
        }
#pragma unroll
        for (int t = 0; t < NOC_TILE; ++t)
#pragma unroll
            for (int v = 0; v < NERF_NV; ++v)
                d[t][v] = vload16(v, scratch + t * NERF_HIDDEN);
    }
}

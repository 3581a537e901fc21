// The NOC model (docs/design.md, "Model") as inline functions shared by training and
// inference: the multi-resolution grid encoding and the ReLU MLP, forward and backward, over a
// tile of NOC_TILE samples (independent FMA chains), vectorised along the hidden units with
// float16. Twin: src/noc/model/model_reference.cpp.
//
// Built with ModelConfig::to_defines(): NOC_LEVELS, NOC_FEATURES, NOC_INPUTS, NOC_HIDDEN,
// NOC_HIDDEN_LAYERS, NOC_TABLE_SIZE, NOC_RES_LIST, NOC_DENSE_LIST; NOC_TILE comes from the
// host/kernel contract. Needs model/vector_sum.cl before it.
//
// Parameters live in the cache buffer layout (docs/design.md, "Cache buffer layout"). `dir` holds
// per component (grid levels, then layers) its offset, stride and size in floats; model m's block
// of component c starts at dir[3c] + m * dir[3c + 1]. A layer block is weights [in][out], then out
// biases.

#define NOC_NV (NOC_HIDDEN / 16)
#define NOC_LAYERS (NOC_HIDDEN_LAYERS + 1)

__constant int noc_res[NOC_LEVELS] = {NOC_RES_LIST};
__constant int noc_dense[NOC_LEVELS] = {NOC_DENSE_LIST};

__attribute__((always_inline)) uint noc_block(__global const uint* dir, int component, uint model) {
    return dir[3 * component] + model * dir[3 * component + 1];
}

// The four vertices around pos (unit square, clamped) at one level and their bilinear weights.
__attribute__((always_inline)) void noc_cell(int level, float2 pos, uint* idx, float* w) {
    int R = noc_res[level];
    float px = clamp(pos.x, 0.0f, 1.0f) * (float)R;
    float py = clamp(pos.y, 0.0f, 1.0f) * (float)R;
    int ix = min((int)floor(px), R - 1), iy = min((int)floor(py), R - 1);
    float fx = px - (float)ix, fy = py - (float)iy;
    int xs[4] = {ix, ix + 1, ix, ix + 1};
    int ys[4] = {iy, iy, iy + 1, iy + 1};
    w[0] = (1.0f - fx) * (1.0f - fy);
    w[1] = fx * (1.0f - fy);
    w[2] = (1.0f - fx) * fy;
    w[3] = fx * fy;
    for (int c = 0; c < 4; ++c) {
        uint x = (uint)xs[c], y = (uint)ys[c];
        idx[c] = noc_dense[level] ? y * (uint)(R + 1) + x
                                  : ((x * 1u) ^ (y * 2654435761u)) & (uint)(NOC_TABLE_SIZE - 1);
    }
}

// The centre of texel i (row * size + col, top row first) of a size×size grid of the unit
// square, y up: where inference, and feedback into the cache, run the network.
__attribute__((always_inline)) float2 noc_texel_pos(uint i, uint size) {
    uint row = i / size, col = i % size;
    return (float2)(((float)col + NOC_TEXEL_CENTRE) / (float)size,
                    ((float)(size - row) - NOC_TEXEL_CENTRE) / (float)size);
}

#define NOC_CELLS (NOC_LEVELS * 4)

// The cells of pos at every level: NOC_CELLS vertex indices and bilinear weights. Training
// computes them once per sample for the forward and the backward pass.
__attribute__((always_inline)) void noc_cells(float2 pos, uint* idx, float* w) {
#pragma unroll
    for (int l = 0; l < NOC_LEVELS; ++l)
        noc_cell(l, pos, idx + 4 * l, w + 4 * l);
}

// Where each grid level of `model` starts.
__attribute__((always_inline)) void noc_level_offsets(__global const uint* dir, uint model,
                                                      uint* off) {
    for (int l = 0; l < NOC_LEVELS; ++l)
        off[l] = noc_block(dir, l, model);
}

__attribute__((always_inline)) void noc_encode_cells(__global const float* P, const uint* level_off,
                                                     const uint* idx, const float* w, float* enc) {
#pragma unroll
    for (int l = 0; l < NOC_LEVELS; ++l) {
        __global const float* G = P + level_off[l];
#if NOC_FEATURES == 2
        float2 v = (float2)(0.0f);
        for (int c = 0; c < 4; ++c)
            v = fma((float2)(w[4 * l + c]), vload2(idx[4 * l + c], G), v);
        enc[2 * l] = v.x;
        enc[2 * l + 1] = v.y;
#else
        for (int f = 0; f < NOC_FEATURES; ++f) {
            float v = 0.0f;
            for (int c = 0; c < 4; ++c)
                v = fma(w[4 * l + c], G[idx[4 * l + c] * NOC_FEATURES + f], v);
            enc[l * NOC_FEATURES + f] = v;
        }
#endif
    }
}

// Scatters d(loss)/d(encoding) into the grid gradients at level_off (an exclusive slice).
__attribute__((always_inline)) void noc_encode_backward_cells(__global float* Gr,
                                                              const uint* level_off,
                                                              const uint* idx, const float* w,
                                                              const float* denc) {
#pragma unroll
    for (int l = 0; l < NOC_LEVELS; ++l) {
        __global float* G = Gr + level_off[l];
#if NOC_FEATURES == 2
        float2 dl = (float2)(denc[2 * l], denc[2 * l + 1]);
        for (int c = 0; c < 4; ++c) {
            uint i = idx[4 * l + c];
            vstore2(fma((float2)(w[4 * l + c]), dl, vload2(i, G)), i, G);
        }
#else
        for (int c = 0; c < 4; ++c)
            for (int f = 0; f < NOC_FEATURES; ++f)
                G[idx[4 * l + c] * NOC_FEATURES + f] += w[4 * l + c] * denc[l * NOC_FEATURES + f];
#endif
    }
}

__attribute__((always_inline)) void noc_encode(__global const float* P, __global const uint* dir,
                                               uint model, float2 pos, float* enc) {
    uint off[NOC_LEVELS], idx[NOC_CELLS];
    float w[NOC_CELLS];
    noc_level_offsets(dir, model, off);
    noc_cells(pos, idx, w);
    noc_encode_cells(P, off, idx, w, enc);
}

__attribute__((always_inline)) void noc_encode_backward(__global float* Gr,
                                                        __global const uint* dir, uint model,
                                                        float2 pos, const float* denc) {
    uint off[NOC_LEVELS], idx[NOC_CELLS];
    float w[NOC_CELLS];
    noc_level_offsets(dir, model, off);
    noc_cells(pos, idx, w);
    noc_encode_backward_cells(Gr, off, idx, w, denc);
}

// Forward over a tile, reading layer l's block at W + off[l] (weights [in][out], then biases)
// from the address space SPACE: generated for __global (CBL, training and inference) and
// __local (weights staged per work-group on GPUs). x: inputs [NOC_TILE][NOC_INPUTS]; act:
// post-ReLU activations of the hidden layers [NOC_HIDDEN_LAYERS][NOC_TILE][NOC_HIDDEN]; out:
// [NOC_TILE].
#define NOC_DEFINE_MLP_FORWARD(NAME, SPACE)                                                        \
    __attribute__((always_inline)) void NAME(SPACE const float* Wbase, const uint* off,            \
                                             const float* x, float* act, float* out) {             \
        _Pragma("unroll") for (int l = 0; l < NOC_HIDDEN_LAYERS; ++l) {                            \
            int in = l == 0 ? NOC_INPUTS : NOC_HIDDEN;                                             \
            const float* a = l == 0 ? x : act + (l - 1) * NOC_TILE * NOC_HIDDEN;                   \
            SPACE const float* W = Wbase + off[l];                                                 \
            SPACE const float* B = W + in * NOC_HIDDEN;                                            \
            float16 acc[NOC_TILE][NOC_NV];                                                         \
            _Pragma("unroll") for (int v = 0; v < NOC_NV; ++v) {                                   \
                float16 b = vload16(v, B);                                                         \
                _Pragma("unroll") for (int t = 0; t < NOC_TILE; ++t) acc[t][v] = b;                \
            }                                                                                      \
            for (int k = 0; k < in; ++k)                                                           \
                _Pragma("unroll") for (int v = 0; v < NOC_NV; ++v) {                               \
                    float16 w = vload16(v, W + k * NOC_HIDDEN);                                    \
                    _Pragma("unroll") for (int t = 0; t < NOC_TILE; ++t) acc[t][v] =               \
                        fma((float16)(a[t * in + k]), w, acc[t][v]);                               \
                }                                                                                  \
            float* o = act + l * NOC_TILE * NOC_HIDDEN;                                            \
            _Pragma("unroll") for (int t = 0; t < NOC_TILE; ++t)                                   \
                _Pragma("unroll") for (int v = 0; v < NOC_NV; ++v)                                 \
                    vstore16(fmax(acc[t][v], (float16)(0.0f)), v, o + t * NOC_HIDDEN);             \
        }                                                                                          \
        SPACE const float* W = Wbase + off[NOC_HIDDEN_LAYERS];                                     \
        const float* a = act + (NOC_HIDDEN_LAYERS - 1) * NOC_TILE * NOC_HIDDEN;                    \
        _Pragma("unroll") for (int t = 0; t < NOC_TILE; ++t) {                                     \
            float16 s = (float16)(0.0f);                                                           \
            _Pragma("unroll") for (int v = 0; v < NOC_NV; ++v) s =                                 \
                fma(vload16(v, a + t * NOC_HIDDEN), vload16(v, W), s);                             \
            out[t] = noc_hsum16(s) + W[NOC_HIDDEN];                                                \
        }                                                                                          \
    }

NOC_DEFINE_MLP_FORWARD(noc_mlp_forward_global, __global)
NOC_DEFINE_MLP_FORWARD(noc_mlp_forward_local, __local)

// The layer offsets of `model` in a CBL buffer.
__attribute__((always_inline)) void noc_layer_offsets(__global const uint* dir, uint model,
                                                      uint* off) {
    for (int l = 0; l < NOC_LAYERS; ++l)
        off[l] = noc_block(dir, NOC_LEVELS + l, model);
}

__attribute__((always_inline)) void noc_mlp_forward(__global const float* P,
                                                    __global const uint* dir, uint model,
                                                    const float* x, float* act, float* out) {
    uint off[NOC_LAYERS];
    noc_layer_offsets(dir, model, off);
    noc_mlp_forward_global(P, off, x, act, out);
}

// Backward over a tile: dout [NOC_TILE] is d(loss)/d(output). Weight and bias gradients are
// added into model `gmodel` of the gradient buffer Gr (laid out by gdir); dx receives
// d(loss)/d(inputs) [NOC_TILE][NOC_INPUTS]. PT holds the same parameters with every layer's
// weights transposed to [out][in] (CacheBufferLayout::transposed_weights), so that the hidden
// layers' d(loss)/d(input) is a vectorised sum over outputs rather than one horizontal sum per
// input and sample.
__attribute__((always_inline)) void
noc_mlp_backward(__global const float* P, __global const float* PT, __global const uint* dir,
                 uint model, __global float* Gr, __global const uint* gdir, uint gmodel,
                 const float* x, const float* act, const float* dout, float* dx) {
    float16 d[NOC_TILE][NOC_NV];
    float scratch[NOC_TILE * NOC_HIDDEN];
    {
        // Output layer: weights [NOC_HIDDEN][1], bias [1].
        int c = NOC_LEVELS + NOC_HIDDEN_LAYERS;
        __global const float* W = P + noc_block(dir, c, model);
        __global float* GW = Gr + noc_block(gdir, c, gmodel);
        const float* a = act + (NOC_HIDDEN_LAYERS - 1) * NOC_TILE * NOC_HIDDEN;
        float db = 0.0f;
#pragma unroll
        for (int t = 0; t < NOC_TILE; ++t)
            db += dout[t];
#pragma unroll
        for (int v = 0; v < NOC_NV; ++v) {
            float16 w = vload16(v, W);
            float16 g = vload16(v, GW);
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t) {
                float16 at = vload16(v, a + t * NOC_HIDDEN);
                g = fma((float16)(dout[t]), at, g);
                d[t][v] = select((float16)(0.0f), w * dout[t], isgreater(at, (float16)(0.0f)));
            }
            vstore16(g, v, GW);
        }
        GW[NOC_HIDDEN] += db;
    }
#pragma unroll
    for (int l = NOC_HIDDEN_LAYERS - 1; l >= 0; --l) {
        int in = l == 0 ? NOC_INPUTS : NOC_HIDDEN;
        const float* a = l == 0 ? x : act + (l - 1) * NOC_TILE * NOC_HIDDEN;
        int c = NOC_LEVELS + l;
        __global float* GW = Gr + noc_block(gdir, c, gmodel);
        __global float* GB = GW + in * NOC_HIDDEN;
#pragma unroll
        for (int v = 0; v < NOC_NV; ++v) {
            float16 g = vload16(v, GB);
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
                g += d[t][v];
            vstore16(g, v, GB);
        }
        // Weight gradients: GW[k][:] += sum_t a[t][k] * d[t][:].
        for (int k = 0; k < in; ++k)
#pragma unroll
            for (int v = 0; v < NOC_NV; ++v) {
                float16 g = vload16(v, GW + k * NOC_HIDDEN);
#pragma unroll
                for (int t = 0; t < NOC_TILE; ++t)
                    g = fma((float16)(a[t * in + k]), d[t][v], g);
                vstore16(g, v, GW + k * NOC_HIDDEN);
            }
        if (l == 0) {
            // The encoding is narrow (NOC_INPUTS): horizontal sums over rows of W are cheap here.
            __global const float* W = P + noc_block(dir, c, model);
            for (int k = 0; k < in; ++k) {
                float16 dxv[NOC_TILE];
#pragma unroll
                for (int t = 0; t < NOC_TILE; ++t)
                    dxv[t] = (float16)(0.0f);
#pragma unroll
                for (int v = 0; v < NOC_NV; ++v) {
                    float16 w = vload16(v, W + k * NOC_HIDDEN);
#pragma unroll
                    for (int t = 0; t < NOC_TILE; ++t)
                        dxv[t] = fma(w, d[t][v], dxv[t]);
                }
#pragma unroll
                for (int t = 0; t < NOC_TILE; ++t)
                    dx[t * in + k] = noc_hsum16(dxv[t]);
            }
        } else {
            // Hidden input: dx[t][:] = sum_j d[t][j] * WT[j][:], with WT [out][in].
            __global const float* WT = PT + noc_block(dir, c, model);
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
#pragma unroll
                for (int v = 0; v < NOC_NV; ++v)
                    vstore16(d[t][v], v, scratch + t * NOC_HIDDEN);
            float16 s[NOC_TILE][NOC_NV];
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
#pragma unroll
                for (int v = 0; v < NOC_NV; ++v)
                    s[t][v] = (float16)(0.0f);
            for (int j = 0; j < NOC_HIDDEN; ++j)
#pragma unroll
                for (int v = 0; v < NOC_NV; ++v) {
                    float16 w = vload16(v, WT + j * NOC_HIDDEN);
#pragma unroll
                    for (int t = 0; t < NOC_TILE; ++t)
                        s[t][v] = fma((float16)(scratch[t * NOC_HIDDEN + j]), w, s[t][v]);
                }
#pragma unroll
            for (int t = 0; t < NOC_TILE; ++t)
#pragma unroll
                for (int v = 0; v < NOC_NV; ++v) {
                    float16 av = vload16(v, a + t * NOC_HIDDEN);
                    d[t][v] = select((float16)(0.0f), s[t][v], isgreater(av, (float16)(0.0f)));
                }
        }
    }
}

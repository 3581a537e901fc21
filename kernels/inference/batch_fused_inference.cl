// Batch-fused inference (BFI, docs/design.md "Batch-fused inference"): one launch infers every
// band texel of every model of a cache group into one page of the texture pool, the encoding
// and all layers fused. Requires model/model.cl before it. Twin:
// src/noc/inference/reference_texture.cpp.
//
// Work: `entries` (uint4 per work-item: model, first band texel in `band`, count <= NOC_TILE,
// pool slot) — a tile of texels of one model. `band` holds texel indices (row * size + col,
// top row first) of each model's band texels. Texel centres are those of the size×size grid
// of the unit square, so `size` may differ from the training grid (re-inference).
//
// Build options: NOC_POOL_IMAGE=1 writes into an image2d_array_t page (GPUs), 0 into a float
// buffer page of slots×size×size (CPU devices, where PoCL emulates images). NOC_STAGE_LOCAL=1
// stages each work-group's model MLP in __local (GPUs; entries are padded so a work-group
// never spans two models); 0 reads the weights from __global, where the CPU cache keeps them.

#ifndef NOC_POOL_IMAGE
#define NOC_POOL_IMAGE 0
#endif
#ifndef NOC_STAGE_LOCAL
#define NOC_STAGE_LOCAL 0
#endif

#if NOC_POOL_IMAGE
#define NOC_PAGE_ARG write_only image2d_array_t page
#else
#define NOC_PAGE_ARG __global float* page
#endif

#if NOC_POOL_IMAGE
#define NOC_STORE(slot, i, size, v)                                                                \
    write_imagef(page, (int4)((int)((i) % (size)), (int)((i) / (size)), (int)(slot), 0),           \
                 (float4)((v), 0.0f, 0.0f, 1.0f))
#else
#define NOC_STORE(slot, i, size, v)                                                                \
    page[((size_t)(slot) * (size) + (i) / (size)) * (size) + (i) % (size)] = (v)
#endif

// Interior and exterior texels, exactly 1 and 0, without the network; band texels get 0 here
// and are overwritten by bfi_infer. Global: (size * size, models on this page).
// models: uint2 (model, slot), this launch's from first_model on; masks: size×size per model.
__kernel void bfi_mask_texels(__global const uint2* models, uint first_model,
                              __global const uchar* masks, uint size, NOC_PAGE_ARG) {
    uint i = get_global_id(0), m = get_global_id(1);
    if (i >= size * size) return;
    uint2 ms = models[first_model + m];
    uchar k = masks[(size_t)ms.x * size * size + i];
    NOC_STORE(ms.y, i, size, k == NOC_MASK_INTERIOR ? 1.0f : 0.0f);
}

__kernel void bfi_infer(__global const float* P, __global const uint* dir,
                        __global const uint4* entries, uint first_entry, uint n_entries,
                        __global const uint* band, uint size, NOC_PAGE_ARG) {
    uint e = get_global_id(0);
#if NOC_STAGE_LOCAL
    // Entries come padded (count 0) so that all of a work-group's entries share one model.
    __local float W[NOC_LAYER_FLOATS];
    uint4 head =
        entries[first_entry + min((uint)get_group_id(0) * (uint)get_local_size(0), n_entries - 1)];
    uint goff[NOC_LAYERS], off[NOC_LAYERS];
    noc_layer_offsets(dir, head.x, goff);
    uint o = 0;
    for (int l = 0; l < NOC_LAYERS; ++l) {
        int in = l == 0 ? NOC_INPUTS : NOC_HIDDEN, out = l == NOC_HIDDEN_LAYERS ? 1 : NOC_HIDDEN;
        uint n = (uint)(in * out + out);
        for (uint k = get_local_id(0); k < n; k += get_local_size(0))
            W[o + k] = P[goff[l] + k];
        off[l] = o;
        o += n;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
#endif
    if (e >= n_entries) return;
    uint4 en = entries[first_entry + e];
    if (en.z == 0) return; // padding
    float x[NOC_TILE * NOC_INPUTS];
    float act[NOC_HIDDEN_LAYERS * NOC_TILE * NOC_HIDDEN];
    float o4[NOC_TILE];
    for (int t = 0; t < NOC_TILE; ++t) {
        uint i = band[en.y + min((uint)t, en.z - 1)];
        noc_encode(P, dir, en.x, noc_texel_pos(i, size), x + t * NOC_INPUTS);
    }
#if NOC_STAGE_LOCAL
    noc_mlp_forward_local(W, off, x, act, o4);
#else
    noc_mlp_forward(P, dir, en.x, x, act, o4);
#endif
    for (uint t = 0; t < en.z; ++t) {
        uint i = band[en.y + t];
        NOC_STORE(en.w, i, size, clamp(o4[t], 0.0f, 1.0f));
    }
}

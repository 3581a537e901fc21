// The backward pass of the render path (docs/design.md, "Edit feedback"): d(loss)/d(texel) of a
// buffer-pool texture from d(loss)/d(pixel) of its render (bilinear sample, opacity clamp,
// blend). Each texel gathers the pixels whose bilinear sample reads it, in a fixed order: no
// atomics, the same sums on every run. Requires render/render_path.cl before it. Twin:
// render_alpha_backward_reference() in src/noc/render/render_reference.cpp (written as a scatter).

// The weight texel t gets along one axis from a sample at x (texel units, texel i at x = i),
// clamp to edge, as noc_sample_buffer computes it.
__attribute__((always_inline)) float noc_axis_weight(float x, int t, int size) {
    float f0 = floor(x), f = x - f0;
    int i0 = clamp((int)f0, 0, size - 1), i1 = clamp((int)f0 + 1, 0, size - 1);
    return (i0 == t ? 1.0f - f : 0.0f) + (i1 == t ? f : 0.0f);
}

// Pixels along one axis of `out` whose samples can read texel t of `size` (a margin of one pixel
// each side; the edge texels also serve every pixel clamped onto them).
__attribute__((always_inline)) int2 noc_pixel_range(int t, int size, uint out) {
    float s = (float)out / (float)size;
    int lo = t == 0 ? 0 : max(0, (int)floor(((float)t - 0.5f) * s - 0.5f) - 1);
    int hi = t == size - 1 ? (int)out - 1
                           : min((int)out - 1, (int)ceil(((float)t + 1.5f) * s - 0.5f) + 1);
    return (int2)(lo, hi);
}

// Global: (size, size[, count]): textures slot .. slot + count - 1. dout: count images of
// out_w × out_h back to back; dpage: a page like `page` (slots × size² floats), of which those
// textures are written.
__kernel void render_alpha_backward_buffer(__global const float* page, uint slot, uint size,
                                           uint out_w, uint out_h, float threshold, float spread,
                                           float k, float fore, float back,
                                           __global const float* dout, __global float* dpage) {
    int tx = (int)get_global_id(0), ty = (int)get_global_id(1);
    uint z = get_global_id(2);
    if (tx >= (int)size || ty >= (int)size) return;
    slot += z;
    dout += (size_t)z * out_w * out_h;
    __global const float* tex = page + (size_t)slot * size * size;
    int2 xr = noc_pixel_range(tx, (int)size, out_w), yr = noc_pixel_range(ty, (int)size, out_h);
    float slope = 2.0f * spread * noc_fill_k(k, spread);
    float acc = 0.0f;
    for (int py = yr.x; py <= yr.y; ++py) {
        float v = ((float)py + 0.5f) / (float)out_h;
        float wy = noc_axis_weight(v * (float)size - 0.5f, ty, (int)size);
        if (wy == 0.0f) continue;
        for (int px = xr.x; px <= xr.y; ++px) {
            float u = ((float)px + 0.5f) / (float)out_w;
            float wx = noc_axis_weight(u * (float)size - 0.5f, tx, (int)size);
            if (wx == 0.0f) continue;
            float o = (noc_sample_buffer(tex, (int)size, u, v) - threshold) * slope + 0.5f;
            if (o <= 0.0f || o >= 1.0f) continue; // the opacity clamp
            acc += dout[py * out_w + px] * (fore - back) * slope * wx * wy;
        }
    }
    dpage[(size_t)slot * size * size + (size_t)ty * size + tx] = acc;
}

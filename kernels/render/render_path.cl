// The one alpha-test + blend path (docs/design.md, "Rendering") that every renderer uses. Twin:
// render_alpha_reference() in src/noc/render/render_reference.cpp.
//
// A texture is S×S normalised-SDF texels, top row first. An output pixel (x, y) of a W×H image
// samples the texture at the matching point of the unit square with bilinear filtering,
// texel-centre convention and clamp to edge; k = output pixels per texel.

// The fill's pixels per texel: k, but never below 1 / (2 r). A saturated texel says "r texels or
// more from the outline", so below that a texel of pure exterior would still draw a faint square
// (0.5 - r k > 0) around a glyph drawn small; the ramp gets sharper than a pixel instead.
__attribute__((always_inline)) float noc_fill_k(float k, float spread) {
    return fmax(k, 0.5f / spread);
}

__attribute__((always_inline)) float noc_opacity(float sdf, float threshold, float spread,
                                                 float k) {
    return clamp((sdf - threshold) * 2.0f * spread * noc_fill_k(k, spread) + 0.5f, 0.0f, 1.0f);
}

__attribute__((always_inline)) float noc_blend(float fore, float back, float o) {
    return fore * o + back * (1.0f - o);
}

__constant sampler_t noc_linear_normalized =
    CLK_NORMALIZED_COORDS_TRUE | CLK_ADDRESS_CLAMP_TO_EDGE | CLK_FILTER_LINEAR;
// PoCL picks the wrong layer of an image2d_array_t with normalised coordinates
// (docs/pocl.md, "Images"): arrays are sampled in pixel coordinates.
__constant sampler_t noc_linear_pixels =
    CLK_NORMALIZED_COORDS_FALSE | CLK_ADDRESS_CLAMP_TO_EDGE | CLK_FILTER_LINEAR;

__kernel void render_alpha_image2d(read_only image2d_t tex, uint out_w, uint out_h, float threshold,
                                   float spread, float k, float fore, float back,
                                   __global float* out) {
    uint x = get_global_id(0), y = get_global_id(1);
    if (x >= out_w || y >= out_h) return;
    float2 uv = (float2)(((float)x + 0.5f) / (float)out_w, ((float)y + 0.5f) / (float)out_h);
    float sdf = read_imagef(tex, noc_linear_normalized, uv).x;
    out[y * out_w + x] = noc_blend(fore, back, noc_opacity(sdf, threshold, spread, k));
}

__kernel void render_alpha_image2d_array(read_only image2d_array_t tex, int layer, uint out_w,
                                         uint out_h, float threshold, float spread, float k,
                                         float fore, float back, __global float* out) {
    uint x = get_global_id(0), y = get_global_id(1);
    if (x >= out_w || y >= out_h) return;
    float tw = (float)get_image_width(tex), th = (float)get_image_height(tex);
    float4 c = (float4)(((float)x + 0.5f) / (float)out_w * tw,
                        ((float)y + 0.5f) / (float)out_h * th, (float)layer, 0.0f);
    float sdf = read_imagef(tex, noc_linear_pixels, c).x;
    out[y * out_w + x] = noc_blend(fore, back, noc_opacity(sdf, threshold, spread, k));
}

// The buffer backend of the texture pool: slot `slot` of a page of size×size float textures,
// bilinear by hand with the same conventions as the sampler (texel centres, clamp to edge).
__attribute__((always_inline)) float noc_sample_buffer(__global const float* tex, int size, float u,
                                                       float v) {
    float x = u * (float)size - 0.5f, y = v * (float)size - 0.5f;
    float fx0 = floor(x), fy0 = floor(y);
    float fx = x - fx0, fy = y - fy0;
    int x0 = clamp((int)fx0, 0, size - 1), x1 = clamp((int)fx0 + 1, 0, size - 1);
    int y0 = clamp((int)fy0, 0, size - 1), y1 = clamp((int)fy0 + 1, 0, size - 1);
    float a = tex[y0 * size + x0], b = tex[y0 * size + x1];
    float c = tex[y1 * size + x0], d = tex[y1 * size + x1];
    return (1.0f - fy) * ((1.0f - fx) * a + fx * b) + fy * ((1.0f - fx) * c + fx * d);
}

// Global (out_w, out_h[, count]): textures slot .. slot + count - 1 into `count` images back to
// back (edit feedback renders many glyphs per launch).
__kernel void render_alpha_buffer(__global const float* page, uint slot, uint size, uint out_w,
                                  uint out_h, float threshold, float spread, float k, float fore,
                                  float back, __global float* out) {
    uint x = get_global_id(0), y = get_global_id(1), z = get_global_id(2);
    if (x >= out_w || y >= out_h) return;
    __global const float* tex = page + (size_t)(slot + z) * size * size;
    out += (size_t)z * out_w * out_h;
    float sdf = noc_sample_buffer(tex, (int)size, ((float)x + 0.5f) / (float)out_w,
                                  ((float)y + 0.5f) / (float)out_h);
    out[y * out_w + x] = noc_blend(fore, back, noc_opacity(sdf, threshold, spread, k));
}

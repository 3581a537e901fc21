#pragma once
// Host side of kernels/render.cl (SPEC §5: bilinear, texel centres, clamp to edge; opacity
// o = clamp((sdf - t_o) 2 r k + 0.5, 0, 1); blend(fore, back, o)), and its C++ twin.
#include "noc/cl_runtime.hpp"
#include "noc/texture_pool.hpp"

#include <vector>

namespace noc {

struct RenderSettings {
    float threshold = 0.5f; // t_o
    float spread = 4.0f;    // r, texels
    // Output pixels per texel; 0 derives it from the sizes (out_w / tex_size, e.g. 8 for 512/64).
    float pixels_per_texel = 0.0f;
    float foreground = 1.0f; // white on black, as SPEC §6 renders
    float background = 0.0f;
};

// k used for a render of a tex_size texture into out_w × out_h pixels.
float render_pixels_per_texel(const RenderSettings& s, int tex_size, int out_w, int out_h);

class RenderPath {
  public:
    explicit RenderPath(Runtime& runtime);

    // Renders an S×S texture (top row first) through an image2d_t; returns out_w×out_h
    // floats, top row first.
    std::vector<float> render(const std::vector<float>& texture, int tex_size, int out_w, int out_h,
                              const RenderSettings& settings = {});
    // The same through layer `layer` of an image2d_array_t holding `layers` (each S×S).
    std::vector<float> render_array_layer(const std::vector<std::vector<float>>& layers,
                                          int tex_size, int layer, int out_w, int out_h,
                                          const RenderSettings& settings = {});

    // Device-side entry points for renderers that keep textures resident.
    void render(const cl::Image2D& texture, int tex_size, cl::Buffer& out, int out_w, int out_h,
                const RenderSettings& settings);
    void render(const cl::Image2DArray& texture, int tex_size, int layer, cl::Buffer& out,
                int out_w, int out_h, const RenderSettings& settings);

    // A texture of the pool, through its backend: hardware sampling of an image2d_array layer,
    // or manual bilinear from a buffer page. Returns out_w×out_h floats, top row first.
    std::vector<float> render_slot(const TexturePool& pool, PoolSlot slot, int out_w, int out_h,
                                   const RenderSettings& settings = {});
    void render_slot(const TexturePool& pool, PoolSlot slot, cl::Buffer& out, int out_w, int out_h,
                     const RenderSettings& settings);

  private:
    void require_images() const;
    Runtime* runtime_;
    cl::Kernel image2d_kernel_;
    cl::Kernel array_kernel_;
    cl::Kernel buffer_kernel_;
};

// Bilinear sampling as SPEC §5 defines it, in double precision (the C++ references' one
// sampler): texture size×size, top row first; (x, y) in texel units of the texel-centre
// convention (texel i has its value at x = i), clamp to edge.
double bilinear_reference(const float* texture, int size, double x, double y);

// The plain C++ twin (double precision bilinear), same conventions.
std::vector<float> render_alpha_reference(const std::vector<float>& texture, int tex_size,
                                          int out_w, int out_h,
                                          const RenderSettings& settings = {});

} // namespace noc

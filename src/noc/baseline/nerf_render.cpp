#include "noc/baseline/nerf_render.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/launch_params.hpp"

#include <algorithm>

namespace noc {

std::vector<std::vector<float>> render_nerf(Runtime& rt, const NerfModels& models, int out_w,
                                            int out_h, const RenderSettings& s, double* seconds) {
    const std::uint32_t P = models.config.total_params();
    if (models.params.size() != std::size_t(models.glyphs) * P)
        throw Error(ErrorKind::InvalidArgument, "NeRF-MLP render: the parameters do not hold " +
                                                    std::to_string(models.glyphs) + " models");
    check_render_sizes(std::size_t(models.size) * models.size, models.size, out_w, out_h);
    std::vector<std::vector<float>> images(models.glyphs);
    if (seconds) *seconds = 0;
    if (models.glyphs == 0) return images;
    const float k = render_pixels_per_texel(s, models.size, out_w, out_h);
    const std::size_t pixels = std::size_t(out_w) * out_h;
    // Images per launch: up to 64 MiB of output at a time.
    const std::uint32_t per_launch =
        static_cast<std::uint32_t>(std::clamp<std::size_t>((64u << 20) / (pixels * 4), 1, 4096));
    cl::Program prog = build_program(rt,
                                     {"model/vector_sum.cl", "render/render_path.cl",
                                      "baseline/nerf.cl", "baseline/nerf_render.cl"},
                                     models.config.to_defines());
    Kernel kernel(rt, prog, "nerf_render");
    if (models.masks.size() != std::size_t(models.glyphs) * models.size * models.size)
        throw Error(ErrorKind::InvalidArgument, "NeRF-MLP render: one mask per model");
    cl::Buffer bp = upload(rt, models.params, "the NeRF-MLP parameters");
    cl::Buffer bmask = upload(rt, models.masks, "the NeRF-MLP masks");
    const std::uint32_t most = std::min(per_launch, models.glyphs);
    cl::Buffer bout = device_buffer(rt, std::size_t(most) * pixels * sizeof(float),
                                    "the NeRF-MLP renders", Access::WriteOnly);
    // Small work-groups of tiles of an MLP, as the BFI's (PoCL's own choice of a large group
    // overflows its stacks with the tiles' private arrays).
    const std::size_t local = launch_params(rt.info()).tile_mlp_local;
    const std::size_t tiles = (std::size_t(out_w) + NOC_TILE - 1) / NOC_TILE;
    for (std::uint32_t first = 0; first < models.glyphs; first += most) {
        const std::uint32_t n = std::min(most, models.glyphs - first);
        const LaunchShape sh = kernel.shape(cl::NDRange(tiles, static_cast<std::size_t>(out_h), n),
                                            cl::NDRange(local, 1, 1));
        cl::Event ev = kernel.launch(sh.global, sh.local, bp, bmask,
                                     static_cast<cl_uint>(models.size), static_cast<cl_uint>(first),
                                     static_cast<cl_uint>(out_w), static_cast<cl_uint>(out_h),
                                     s.threshold, s.spread, k, s.foreground, s.background, bout);
        if (seconds) *seconds += event_seconds(ev);
        for (std::uint32_t i = 0; i < n; ++i) {
            images[first + i].resize(pixels);
            download_bytes(rt, bout, std::size_t(i) * pixels * sizeof(float),
                           pixels * sizeof(float), images[first + i].data(),
                           "the NeRF-MLP renders");
        }
    }
    return images;
}

} // namespace noc

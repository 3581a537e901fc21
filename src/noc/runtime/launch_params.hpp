#pragma once
// Per-device launch parameters: one small table, keyed by device class, holding every
// work-group size and kernel-shape choice the stages make, so a GPU shape is tuned in one
// place. The CPU row is measured on PoCL (docs/measurements.md); the GPU rows start from the
// shapes GPUs are built for (hardware sampling, __local staging, a pixel per work-item) and
// are the place to record what a device run measures. Every launch in src/ takes its work-group
// from here, through Kernel::shape (launch.hpp), which fits it to what the device reports for
// the kernel; tools/check-launches (a ctest) fails on a launch that does not, unless the launch
// says why (one work-item by design).
#include "noc/export/noc_core_export.h"
#include "noc/runtime/device.hpp"

#include <cstddef>

namespace noc {

// LlvmpipeCpu: Mesa's llvmpipe (rusticl), a CPU driver that runs a work-group's work-items as
// SIMD lanes, GPU-like, where PoCL runs work-items one after another.
enum class DeviceClass { Cpu, LlvmpipeCpu, NvidiaGpu, AmdGpu, IntelGpu, OtherGpu, Other };
NOC_CORE_EXPORT DeviceClass device_class(const DeviceInfo& device);
NOC_CORE_EXPORT const char* device_class_name(DeviceClass c);

struct NOC_CORE_EXPORT LaunchParams {
    // Texture pool pages and real-time frames as images (hardware sampling, image writes)
    // rather than buffers with manual bilinear (PoCL emulates images ~10x slower).
    bool pool_images = false;
    bool frame_images = false;
    // Shade 16-pixel spans with float16 vectors (CPU) rather than a pixel per work-item.
    bool shade_spans = false;
    // Stage each BFI work-group's MLP in __local (fast memory on GPUs, ordinary memory on PoCL).
    bool bfi_stage_local = false;
    // Train with a work-group per (gradient chunk, glyph) whose work-items share rounds of
    // samples in __local (model/train_launch.hpp), rather than a work-item per (chunk, glyph).
    bool train_work_groups = false;
    std::size_t train_local = 64;   // work-items per training work-group (at most the device's)
    std::size_t train_round = 32;   // samples per round (fewer where __local is short)
    std::size_t bfi_local = 16;     // BFI work-items (tiles of texels) per work-group
    std::size_t mask_local = 64;    // texels per bfi_mask_texels, mask_texels work-group
    std::size_t sdf_local = 64;     // SDF kernels; PoCL's own choice overflows its stacks
    std::size_t adam_local = 64;    // parameters per adam_flat_step, texel_adam work-group
    std::size_t bin_local = 64;     // instances per binning work-group
    std::size_t sort_local = 16;    // tiles per sorting work-group
    std::size_t shade_local_x = 32; // shading work-group: pixels (or spans) across
    std::size_t shade_local_y = 8;  // rows
    std::size_t span_local_x = 2;   // spans across, in the span shape

    // Work-items (tiles of texels or pixels) per work-group of the other kernels that run an MLP
    // per tile: texel_forward (fine-tuning), nerf_render, nerf_scene_shade. As small as the
    // BFI's on PoCL, which keeps a work-group's private tile arrays on one thread's stack.
    std::size_t tile_mlp_local = 16;
    // The feedback, render-path and baseline kernels' work-groups (CPU row: their sizes before
    // the table held them). 0 leaves that work-group to the device (cl::NullRange, the global
    // size exact), what PoCL was given for these kernels.
    std::size_t row_local = 0;           // rows per smooth_l1_rows work-group (feedback losses)
    std::size_t alpha_local_x = 0;       // render_alpha_* (a pixel each) and render_alpha_
    std::size_t alpha_local_y = 0;       //   backward_buffer (a texel each): across, rows
    std::size_t grad_pixel_local_x = 8;  // raster_backward_pixels work-group: pixels across
    std::size_t grad_pixel_local_y = 8;  //   rows
    std::size_t grad_scatter_local = 16; // instances per raster_backward_scatter work-group
    std::size_t grad_reduce_local = 64;  // texels per raster_backward_reduce work-group
    std::size_t splat_local = 64;        // splats (or parameters) per gaussian_prepare,
                                         //   gaussian_backward, gaussian_project work-group
    std::size_t splat_tile_local = 16;   // tiles per gaussian_bin_count, _fill work-group
    std::size_t splat_glyph_local = 1;   // glyphs per gaussian_bin_scan, _loss_sum work-group
    std::size_t splat_pixel_local_x = 8; // gaussian_forward work-group: pixels across
    std::size_t splat_pixel_local_y = 8; //   rows
};

NOC_CORE_EXPORT const LaunchParams& launch_params(const DeviceInfo& device);

} // namespace noc

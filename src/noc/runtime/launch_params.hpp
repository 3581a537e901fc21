#pragma once
// Per-device launch parameters: one small table, keyed by device class, holding every
// work-group size and kernel-shape choice the stages make, so a GPU shape is tuned in one
// place. The CPU row is measured on PoCL (docs/measurements.md); the GPU rows start from the
// shapes GPUs are built for (hardware sampling, __local staging, a pixel per work-item) and
// are the place to record what a device run measures.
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
    std::size_t mask_local = 64;    // bfi_mask_texels texels per work-group
    std::size_t sdf_local = 64;     // SDF kernels; PoCL's own choice overflows its stacks
    std::size_t adam_local = 64;    // parameters per Adam work-group
    std::size_t bin_local = 64;     // instances per binning work-group
    std::size_t sort_local = 16;    // tiles per sorting work-group
    std::size_t shade_local_x = 32; // shading work-group: pixels (or spans) across
    std::size_t shade_local_y = 8;  // rows
    std::size_t span_local_x = 2;   // spans across, in the span shape
};

NOC_CORE_EXPORT const LaunchParams& launch_params(const DeviceInfo& device);

} // namespace noc

#include "noc/runtime/launch_params.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace noc {

namespace {

bool contains(std::string haystack, const char* needle) {
    std::transform(haystack.begin(), haystack.end(), haystack.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return haystack.find(needle) != std::string::npos;
}

LaunchParams cpu_row() {
    LaunchParams p;
    p.shade_spans = true;
    return p;
}

// llvmpipe: a CPU in every shape but training, whose work-group shape runs 6x faster there than
// the tile shape (docs/measurements.md) and splits into launches its loop limit lets through.
LaunchParams llvmpipe_row() {
    LaunchParams p = cpu_row();
    p.train_work_groups = true;
    return p;
}

LaunchParams gpu_row() {
    LaunchParams p;
    p.pool_images = true;
    p.frame_images = true;
    p.bfi_stage_local = true;
    p.bfi_local = 64;
    p.tile_mlp_local = 64;
    p.train_work_groups = true;
    // Start values from what GPUs are built for (warps or wavefronts of 32 or 64, groups of 64
    // to 256), not yet measured on one; a kernel that cannot launch a group this large gets
    // it halved to what the device reports (Kernel::shape).
    p.row_local = 64;
    p.alpha_local_x = 16;
    p.alpha_local_y = 16;
    p.grad_pixel_local_x = 16;
    p.grad_pixel_local_y = 8; // each work-item holds 16 layers' frames in private memory
    p.grad_scatter_local = 64;
    p.grad_reduce_local = 256;
    p.splat_local = 64;
    p.splat_tile_local = 64;
    p.splat_glyph_local = 64;
    p.splat_pixel_local_x = 16;
    p.splat_pixel_local_y = 16;
    return p;
}

} // namespace

DeviceClass device_class(const DeviceInfo& d) {
    if (d.is_cpu && !d.is_gpu)
        return contains(d.name, "llvmpipe") ? DeviceClass::LlvmpipeCpu : DeviceClass::Cpu;
    if (!d.is_gpu) return DeviceClass::Other;
    std::string who = d.vendor + " " + d.platform + " " + d.name;
    if (contains(who, "nvidia")) return DeviceClass::NvidiaGpu;
    if (contains(who, "amd") || contains(who, "advanced micro")) return DeviceClass::AmdGpu;
    if (contains(who, "intel")) return DeviceClass::IntelGpu;
    return DeviceClass::OtherGpu;
}

const char* device_class_name(DeviceClass c) {
    switch (c) {
    case DeviceClass::Cpu:
        return "CPU";
    case DeviceClass::LlvmpipeCpu:
        return "CPU (Mesa llvmpipe)";
    case DeviceClass::NvidiaGpu:
        return "NVIDIA GPU";
    case DeviceClass::AmdGpu:
        return "AMD GPU";
    case DeviceClass::IntelGpu:
        return "Intel GPU";
    case DeviceClass::OtherGpu:
        return "GPU";
    case DeviceClass::Other:
        return "other";
    }
    return "other";
}

const LaunchParams& launch_params(const DeviceInfo& d) {
    // The table. GPU vendors share one row until a device run gives them their own numbers.
    static const LaunchParams cpu = cpu_row(), llvmpipe = llvmpipe_row(), nvidia = gpu_row(),
                              amd = gpu_row(), intel = gpu_row(), other_gpu = gpu_row(),
                              other = cpu_row();
    switch (device_class(d)) {
    case DeviceClass::Cpu:
        return cpu;
    case DeviceClass::LlvmpipeCpu:
        return llvmpipe;
    case DeviceClass::NvidiaGpu:
        return nvidia;
    case DeviceClass::AmdGpu:
        return amd;
    case DeviceClass::IntelGpu:
        return intel;
    case DeviceClass::OtherGpu:
        return other_gpu;
    case DeviceClass::Other:
        return other;
    }
    return cpu;
}

} // namespace noc

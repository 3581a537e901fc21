#pragma once
// The NeRF-MLP baseline drawn on an OpenCL device: the network at every pixel centre
// (kernels/baseline/nerf_render.cl), alpha-tested as the render path does. Twin:
// nerf_render_reference.
#include "noc/baseline/nerf_config.hpp"
#include "noc/export/noc_core_export.h"
#include "noc/render/render_reference.hpp"
#include "noc/runtime/runtime.hpp"

#include <vector>

namespace noc {

// One out_w × out_h image per model (top row first). `seconds`, when given, receives the device
// time of the launches.
NOC_CORE_EXPORT std::vector<std::vector<float>>
render_nerf(Runtime& runtime, const NerfModels& models, int out_w, int out_h,
            const RenderSettings& settings = {}, double* seconds = nullptr);

} // namespace noc

#pragma once
// Devices that cut loops short. Mesa's llvmpipe (rusticl with RUSTICL_ENABLE=llvmpipe) ends
// every loop of a work-item once its loops have run 65535 iterations in all (gallivm's loop
// limiter, LP_MAX_TGSI_LOOP_ITERATIONS, shared by every loop of a shader): the kernel then
// completes with no error and wrong results. OpenCL C sets no such limit. Kernels whose
// work-items loop that long (training: a work-item runs a whole gradient chunk) refuse such a
// device before any work; short-looping kernels (one tile or texel per work-item) run there.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/runtime.hpp"

#include <cstdint>
#include <string>

namespace noc {

// The most loop iterations one work-item runs in all its loops together on this runtime's
// device, or 0 for no limit. Measured once per runtime by a probe kernel (one work-item, one
// loop of 2^20 iterations whose result the host replays).
NOC_CORE_EXPORT std::uint64_t loop_iteration_limit(Runtime& runtime);

// Throws ErrorKind::NoDevice, naming the device, its platform and driver version, when the
// device limits loop iterations (above): `kernel` (what is refused) loops longer per work-item.
NOC_CORE_EXPORT void require_unlimited_loops(Runtime& runtime, const std::string& kernel);

namespace detail {
// The probe behind loop_iteration_limit (which keeps its answer in the runtime).
NOC_CORE_EXPORT std::uint64_t probe_loop_limit(Runtime& runtime);
} // namespace detail

} // namespace noc

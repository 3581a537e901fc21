#pragma once
// The texture pool's two backends (inference/texture_pool.hpp): image2d arrays sampled by the
// hardware, or float buffers sampled with manual bilinear; the default follows the device.
#include "noc/export/noc_core_export.h"
#include "noc/runtime/device.hpp"

#include <string>

namespace noc {

enum class PoolBackend { Image, Buffer };

NOC_CORE_EXPORT const char* pool_backend_name(PoolBackend b);
NOC_CORE_EXPORT PoolBackend default_pool_backend(const DeviceInfo& device);
// Parses "image" / "buffer" / "auto" (the device default); throws InvalidArgument.
NOC_CORE_EXPORT PoolBackend parse_pool_backend(const std::string& name, const DeviceInfo& device);

} // namespace noc

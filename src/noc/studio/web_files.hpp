#pragma once
// The studio's page: web/studio/ (index.html, studio.css, studio.js), embedded at build time by
// the kernels' embedder (cmake/NocKernels.cmake), so an installed `noc` reads no web files.
#include "noc/runtime/kernel_sources.hpp"

namespace noc::studio {

KernelSourceSet web_files();

} // namespace noc::studio

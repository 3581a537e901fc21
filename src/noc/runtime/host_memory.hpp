#pragma once
// Host memory policy for applications that stream work through large, short-lived buffers. A
// bake allocates and frees a group's training state once per group; glibc raises its mmap
// threshold each time such a block is freed, so later groups' buffers come from the heap, whose
// freed pages stay resident and fragment: measured, a bake's peak memory then grew with its
// number of groups, by about as much again as the pack it wrote (docs/measurements.md, "Bake
// memory").
#include "noc/export/noc_base_export.h"

namespace noc {

// Serves host blocks of 1 MiB and more from mmap, returned to the system when freed (glibc's
// M_MMAP_THRESHOLD, fixed); a no-op elsewhere. Process-wide: `noc` calls it first thing, and an
// application baking many glyphs may too.
NOC_BASE_EXPORT void map_large_host_blocks();

} // namespace noc

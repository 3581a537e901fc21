#pragma once
// Host memory policy for applications that stream work through large, short-lived buffers. A
// bake allocates and frees a group's training state once per group; glibc raises its mmap
// threshold each time such a block is freed, so later groups' buffers come from the heap, whose
// freed pages stay resident and fragment: measured, a bake's peak memory then grew with its
// number of groups, by about as much again as the pack it wrote (docs/measurements.md, "Bake
// memory").
#include "noc/export/noc_base_export.h"

#include <cstdint>
#include <string>

namespace noc {

// Serves host blocks of 1 MiB and more from mmap, returned to the system when freed (glibc's
// M_MMAP_THRESHOLD, fixed); a no-op elsewhere. Process-wide: `noc` calls it first thing, and an
// application baking many glyphs may too.
NOC_BASE_EXPORT void map_large_host_blocks();

// The host's physical memory in bytes (0 when unknown).
NOC_BASE_EXPORT std::uint64_t physical_memory_bytes();

// What the process is doing now, for an error that cannot say it itself (std::bad_alloc): long
// steps set it ("preparing the training samples of glyphs 0..26 of 26") while they run; "" when
// none is. Process-wide, the last one set wins. An exception leaving an activity records it:
// current_activity() then says what was being done when the exception was thrown, in the
// handler that catches it after the unwinding.
NOC_BASE_EXPORT std::string current_activity();
class NOC_BASE_EXPORT Activity {
  public:
    explicit Activity(std::string what); // sets it; the destructor restores the one before
    ~Activity();
    Activity(const Activity&) = delete;
    Activity& operator=(const Activity&) = delete;

  private:
    std::string before_;
    int exceptions_ = 0;
};

} // namespace noc

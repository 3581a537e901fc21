#pragma once
// PoCL's kernel cache, checked before PoCL reads it. PoCL loads a cached program.bc and the
// kernels' .so files without checking them: a truncated .so ends the process with SIGBUS inside
// dlopen (in a PoCL thread, at the first launch), a truncated program.bc with a PoCL assertion,
// an empty one with "no such kernel". None of these can be caught once PoCL is in, so the files
// are checked by their own length fields (ELF header and segment extents, LLVM bitcode block
// lengths) before the first OpenCL call, and a damaged cache is bypassed for the process
// (POCL_KERNEL_CACHE=0, which PoCL reads when it starts) with one warning naming the folder.
#include "noc/export/noc_base_export.h"

#include <cstddef>
#include <string>

namespace noc {

// Where PoCL keeps its kernel cache: POCL_CACHE_DIR, else $XDG_CACHE_HOME/pocl/kcache, else
// $HOME/.cache/pocl/kcache (PoCL 3's order); empty when none can be named.
NOC_BASE_EXPORT std::string pocl_cache_folder();

// Why the cached file at `path` (a program.bc or a kernel .so) cannot be what PoCL wrote:
// "truncated: 1000 of 14560 bytes", "not LLVM bitcode", ...; empty when its lengths agree.
NOC_BASE_EXPORT std::string pocl_cache_file_damage(const std::string& path);

// The first damaged file in the cache `folder` and why ("FILE: WHY"), or empty. Looks at most
// at `max_files` files (the cache's own files are few thousand; a bound keeps a huge or foreign
// folder from costing time).
NOC_BASE_EXPORT std::string find_pocl_cache_damage(const std::string& folder,
                                                   std::size_t max_files = 50000);

// Once per process, before the first OpenCL call: when PoCL's cache is on and holds a damaged
// file, prints one warning naming the folder and the file and turns the cache off for this
// process, so every program is built afresh. Returns the warning (empty when none).
NOC_BASE_EXPORT std::string guard_pocl_cache();

} // namespace noc

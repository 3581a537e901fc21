#pragma once
// Reading a small untrusted text file whole, its size bounded before anything is read: charset
// files, style files.
#include "noc/export/noc_base_export.h"
#include "noc/runtime/errors.hpp"

#include <cstddef>
#include <string>

namespace noc {

// The bytes of `path`, at most `limit` of them; `what` names the file in messages ("style
// file"). Throws FileNotFound when it does not exist, InvalidArgument when it is not a regular
// file or is larger, Io when reading fails.
// Throws `missing` (FileNotFound by default) when `path` does not exist and InvalidArgument
// when it is not a regular file: a FIFO, a device, a folder or /dev/stdin on a pipe would block
// or never end. Every input file is checked so before it is opened. `what` names it ("image").
NOC_BASE_EXPORT void require_regular_file(const std::string& path, const std::string& what,
                                          ErrorKind missing = ErrorKind::FileNotFound);

NOC_BASE_EXPORT std::string read_bounded_file(const std::string& path, std::size_t limit,
                                              const std::string& what);

} // namespace noc

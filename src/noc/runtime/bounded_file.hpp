#pragma once
// Reading a small untrusted text file whole, its size bounded before anything is read: charset
// files, style files.
#include "noc/export/noc_base_export.h"

#include <cstddef>
#include <string>

namespace noc {

// The bytes of `path`, at most `limit` of them; `what` names the file in messages ("style
// file"). Throws FileNotFound when it does not exist, InvalidArgument when it is not a regular
// file or is larger, Io when reading fails.
NOC_BASE_EXPORT std::string read_bounded_file(const std::string& path, std::size_t limit,
                                              const std::string& what);

} // namespace noc

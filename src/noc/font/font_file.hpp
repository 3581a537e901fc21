#pragma once
// A font file's bytes, read whole: FreeType and HarfBuzz both open fonts from memory, so one
// read serves outlines, shaping, the content hash and embedding in a pack.
#include "noc/export/noc_base_export.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace noc {

// Larger than any real font (CJK collections are tens of MiB); bounds what a path or a pack
// can make noc allocate.
constexpr std::uint64_t kMaxFontFileBytes = std::uint64_t{256} << 20;

// Throws FileNotFound (missing, unreadable), NotAFont (a directory, not a regular file, empty)
// or InvalidArgument (larger than kMaxFontFileBytes).
NOC_BASE_EXPORT std::vector<std::uint8_t> read_font_file(const std::string& path);

} // namespace noc

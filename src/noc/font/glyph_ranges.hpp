#pragma once
// Glyph indices as users write them (`noc bake --glyphs`): decimal indices and inclusive
// ranges separated by commas, e.g. "3-120,200,250-251". Duplicates are dropped, first
// occurrence kept.
#include "noc/export/noc_base_export.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace noc {

// OpenType glyph indices are 16-bit; one bake holds at most this many glyphs.
constexpr std::uint32_t kMaxGlyphIndex = 65535;
constexpr std::size_t kMaxBakeGlyphs = 65536;

// Throws InvalidArgument naming the bad item.
NOC_BASE_EXPORT std::vector<std::uint32_t> parse_glyph_ranges(const std::string& spec);

} // namespace noc

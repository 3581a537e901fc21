#pragma once
// Kerning for atlas metadata: GPOS pair positioning (and the legacy `kern` table) as HarfBuzz
// applies it, which FreeType's FT_Get_Kerning ignores. Each ordered pair of the atlas's
// glyphs with code points is shaped as a two-character string (kerning on, ligatures and
// contextual alternates off); a pair whose first glyph's shaped advance differs from its
// nominal advance is recorded with that difference.
#include "noc/export/noc_atlas_export.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace noc {

class ShapingFont;

struct NOC_ATLAS_EXPORT KerningGlyph {
    std::uint32_t codepoint = 0;
    std::uint32_t glyph_index = 0;
};

struct NOC_ATLAS_EXPORT KerningPair {
    std::uint32_t first = 0, second = 0; // code points
    double advance = 0;                  // font units, added to the first glyph's advance
};

// n glyphs make n² shapings: only the first kMaxKerningGlyphs glyphs with code points take
// part (262,144 shapings, about a second); `truncated` tells whether any were left out.
constexpr std::size_t kMaxKerningGlyphs = 512;
NOC_ATLAS_EXPORT std::vector<KerningPair> kerning_pairs(const ShapingFont& font,
                                                        const std::vector<KerningGlyph>& glyphs,
                                                        bool* truncated = nullptr);

} // namespace noc

#pragma once
// Which glyphs of a font to bake: characters (by code point, through the font's cmap), glyph
// indices, every glyph of the font, and the glyphs HarfBuzz produces when shaping a text
// (ligatures and contextual forms, which no character maps to). One list, in that order of
// sources, without duplicate glyph indices (the first entry of a glyph stays).
#include "noc/export/noc_font_export.h"
#include "noc/font/font_face.hpp"
#include "noc/font/glyph_ranges.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

struct NOC_FONT_EXPORT GlyphRef {
    std::uint32_t glyph_index = 0;
    char32_t codepoint = 0; // 0: none (a glyph no character maps to)
};

struct NOC_FONT_EXPORT GlyphSetSpec {
    std::vector<char32_t> chars;              // --chars, --charset
    std::string closure;                      // --closure: UTF-8 text, shaped with default features
    std::vector<std::uint32_t> glyph_indices; // --glyphs
    bool all_glyphs = false;                  // --all-glyphs
    bool skip_missing = false;                // characters the font lacks are skipped, not errors
};

struct NOC_FONT_EXPORT GlyphSet {
    std::vector<GlyphRef> glyphs;
    std::vector<char32_t> skipped; // characters the font maps to no glyph (skip_missing)
};

// Glyphs chosen by index or by shaping take the lowest code point the cmap maps to them, if
// any. Throws before any work: MissingGlyph naming the first character the font lacks, in
// `chars` or in the closure's text (unless skip_missing: then it is listed in `skipped`),
// InvalidArgument for a glyph index past the font's glyphs, an empty set or one of more than
// kMaxBakeGlyphs glyphs.
NOC_FONT_EXPORT GlyphSet select_glyphs(const FontFace& font, const GlyphSetSpec& spec);

// The glyphs, in order of first appearance, that HarfBuzz's shaping of `utf8` with the font's
// default features (ligatures included) produces.
NOC_FONT_EXPORT std::vector<std::uint32_t> shaped_glyphs(const FontFace& font,
                                                         const std::string& utf8);

} // namespace noc

#pragma once
// Text layout for the real-time renderer: a UTF-8 string shaped with HarfBuzz (GPOS kerning,
// ligatures and contextual forms, which FreeType's FT_Get_Kerning ignores) and turned into
// glyph instances with the pack's glyph fits.
#include "noc/export/noc_text_export.h"
#include "noc/pack/nocpack.hpp"
#include "noc/render/scene.hpp"
#include "noc/text/shaping_font.hpp"

#include <string>
#include <vector>

namespace noc {

struct NOC_TEXT_EXPORT TextStyle {
    float size_px = 64;            // em size on screen
    float color[4] = {1, 1, 1, 1}; // straight RGBA
    float depth = 0;
    std::string features; // HarfBuzz feature list, e.g. "-liga,+smcp"
};

struct NOC_TEXT_EXPORT TextLayout {
    std::vector<GlyphInstance> instances; // texture = glyph's index in the pack
    // Pixel bounds of the instances' texture squares, and the widest line's advance.
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float advance = 0;
};

// Shapes `utf8` with the font the pack was baked from and places it with its baseline starting
// at (x, y) in pixels (y down). Each '\n' (or "\r\n") starts a new line, shaped on its own,
// whose baseline is one line height lower: the pack's recorded line height (the font's own for
// packs without a font identity) at the style's size, rounded to whole pixels. Shaped glyphs are
// found in the pack by glyph index, so ligatures and other glyphs without a code point render when
// baked. Glyphs without an outline (spaces) take their advance only; a shaped glyph the pack lacks
// is an error naming it and its characters. The font must agree with the pack on units per em and
// on every baked character's glyph index and advance (the content hash is checked where the font is
// chosen: pipeline/pack_font.hpp).
NOC_TEXT_EXPORT TextLayout layout_text(const ShapingFont& font, const NocPack& pack,
                                       const std::string& utf8, const TextStyle& style, float x = 0,
                                       float y = 0);
// The same with the font read from a file.
NOC_TEXT_EXPORT TextLayout layout_text(const std::string& font_path, int face_index,
                                       const NocPack& pack, const std::string& utf8,
                                       const TextStyle& style, float x = 0, float y = 0);

} // namespace noc

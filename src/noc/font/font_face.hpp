#pragma once
// Glyph outlines from FreeType (docs/design.md, "Glyph space"): unscaled, unhinted font units,
// composites flattened, lines, quadratics and cubics. TrueType's implied on-curve points (the
// midpoint of two off-curve points) are computed in double precision here rather than through
// FT_Outline_Decompose, which rounds them to whole font units. OpenType CFF and CFF2 outlines
// are drawn by HarfBuzz, which keeps the charstrings' fractions (FreeType cuts them to whole
// units); metrics stay FreeType's.
#include "noc/export/noc_font_export.h"
#include "noc/geometry/shape.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace noc {

struct GlyphFit;

struct NOC_FONT_EXPORT GlyphMetrics { // font units
    double advance = 0;
    double bearing_x = 0; // left side bearing
    double bearing_y = 0; // top of the box above the baseline
    double width = 0;
    double height = 0;
};

// The face's line metrics in font units, as FreeType reports them (hhea, else OS/2; post for
// the underline): descender negative below the baseline, line_height the baseline-to-baseline
// distance, line_gap = line_height - (ascender - descender).
struct NOC_FONT_EXPORT FaceLineMetrics {
    double ascender = 0, descender = 0, line_gap = 0, line_height = 0;
    double underline_position = 0, underline_thickness = 0;
};

struct NOC_FONT_EXPORT GlyphOutline {
    char32_t codepoint = 0;
    std::uint32_t glyph_index = 0;
    Shape shape; // font units, y up
    Bounds bounds;
    GlyphMetrics metrics;
};

class NOC_FONT_EXPORT FontFace {
  public:
    // Reads the whole file (font_file.hpp), then opens it from memory. Throws FileNotFound,
    // NotAFont or FaceIndex.
    explicit FontFace(const std::string& path, int face_index = 0);
    // A font held in memory (embedded, fuzzed); `label` names it in errors.
    FontFace(std::vector<std::uint8_t> bytes, const std::string& label, int face_index = 0);
    ~FontFace();
    FontFace(FontFace&&) noexcept;
    FontFace& operator=(FontFace&&) noexcept;
    FontFace(const FontFace&) = delete;
    FontFace& operator=(const FontFace&) = delete;

    const std::string& path() const;
    std::string stem() const; // file name without directory and extension
    std::string family() const;
    std::string style() const;
    int face_index() const;
    int face_count() const;
    std::string postscript_name() const; // empty when the font has none
    int units_per_em() const;
    FaceLineMetrics line_metrics() const;
    long glyph_count() const;
    // The font file's bytes, as FreeType reads them.
    const std::vector<std::uint8_t>& bytes() const;
    // For each glyph index (glyph_count() entries), the lowest code point the Unicode cmap maps
    // to it; 0 for none.
    std::vector<char32_t> glyph_codepoints() const;
    bool is_cff() const; // PostScript (cubic) outlines

    bool has_char(char32_t codepoint) const;
    // Throws MissingGlyph if the font maps no glyph to the codepoint.
    std::uint32_t glyph_index(char32_t codepoint) const;

    GlyphOutline load_char(char32_t codepoint) const;
    GlyphOutline load_glyph(std::uint32_t glyph_index, char32_t codepoint = 0) const;
    // The outline as FreeType alone gives it: for CFF, coordinates cut to whole font units.
    // The same as load_glyph for other fonts. For tests and comparisons.
    GlyphOutline load_glyph_with_freetype(std::uint32_t glyph_index, char32_t codepoint = 0) const;

    // FreeType's own rasteriser (FT_Outline_Get_Bitmap) on the glyph placed by `fit`, into
    // pixels×pixels 8-bit coverage covering the texel square, top row first. For tests.
    std::vector<std::uint8_t> rasterize_with_freetype(std::uint32_t glyph_index,
                                                      const GlyphFit& fit, int pixels) const;

  private:
    void open(const std::string& label, int face_index);
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// "U+0041"
NOC_FONT_EXPORT std::string codepoint_label(char32_t codepoint);

} // namespace noc

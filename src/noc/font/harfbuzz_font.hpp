#pragma once
// HarfBuzz's font for a font file's bytes, one unit per font unit. HarfBuzz reads SFNT files
// (TrueType, OpenType, collections) itself; any other face FreeType can open is read through
// FreeType instead (hb-ft: FreeType's cmap, advances and extents, and whatever OpenType tables
// FreeType holds: a WOFF file keeps its layout, a Type 1 .pfb/.t1 font has none), so every font
// noc bakes can also be shaped.
#include "noc/export/noc_font_export.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct hb_font_t;

namespace noc {

class NOC_FONT_EXPORT HarfBuzzFont {
  public:
    // `bytes` must outlive this object (read in place). `label` names the font in errors.
    // Throws NotAFont (neither library reads it, or 0 units per em) or FaceIndex.
    HarfBuzzFont(const std::vector<std::uint8_t>& bytes, const std::string& label,
                 int face_index = 0);
    ~HarfBuzzFont();
    HarfBuzzFont(HarfBuzzFont&&) noexcept;
    HarfBuzzFont& operator=(HarfBuzzFont&&) noexcept;

    hb_font_t* get() const;
    unsigned units_per_em() const;
    bool through_freetype() const; // the face was not an SFNT

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace noc

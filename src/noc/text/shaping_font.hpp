#pragma once
// A font opened for shaping with HarfBuzz, from its bytes in memory (a file read whole, or the
// font embedded in a pack). Opened once, shapes any number of texts. WOFF, Type 1 and other faces
// that are not SFNT files are read through FreeType (noc/font/harfbuzz_font.hpp).
#include "noc/export/noc_text_export.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct hb_font_t;

namespace noc {

class NOC_TEXT_EXPORT ShapingFont {
  public:
    // `label` names the font in errors (its path, or "PACK (embedded font)"). Throws NotAFont or
    // FaceIndex.
    ShapingFont(std::vector<std::uint8_t> bytes, std::string label, int face_index = 0);
    // Reads the file whole (font_file.hpp) first.
    static ShapingFont from_file(const std::string& path, int face_index = 0);
    ~ShapingFont();
    ShapingFont(ShapingFont&&) noexcept;
    ShapingFont& operator=(ShapingFont&&) noexcept;

    const std::string& label() const;
    int face_index() const;
    unsigned units_per_em() const;
    // HarfBuzz's font, scaled to one unit per font unit.
    hb_font_t* hb() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace noc

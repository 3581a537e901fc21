#pragma once
// The font a pack's text is shaped with, found and verified. In order: the file the caller
// names (`noc render --font`), else the font embedded in the pack, else a file named after the
// pack's font (.ttf, .otf or .ttc) beside the pack. Whichever it is, when the pack records the
// font's SHA-256 (format version 3) a font with another hash is refused, naming both files;
// older packs are checked by units per em, glyph indices and advances only (text_layout.hpp).
#include "noc/export/noc_api_export.h"
#include "noc/font/font_face.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/text/shaping_font.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

// The font file to read: `font_option` when not empty, "" for the pack's embedded font, else
// the file beside `pack_path`. Throws FileNotFound (asking for --font) when there is none.
NOC_API_EXPORT std::string find_pack_font(const NocPack& pack, const std::string& pack_path,
                                          const std::string& font_option = {});

// Opens what find_pack_font chose ("" for the embedded font), verified against the pack. The
// face is the pack's recorded face index, or `face_index` for packs that record none.
NOC_API_EXPORT ShapingFont open_pack_font(const NocPack& pack, const std::string& pack_path,
                                          const std::string& font_path, int face_index = 0);

// The same font opened for its outlines (noc refine fits a pack's models to them again).
NOC_API_EXPORT FontFace open_pack_font_face(const NocPack& pack, const std::string& pack_path,
                                            const std::string& font_path, int face_index = 0);

// Throws InvalidArgument, naming `font_label` and `pack_label`, when the pack records a hash and
// `bytes` have another one.
NOC_API_EXPORT void check_pack_font(const NocPack& pack, const std::string& pack_label,
                                    const std::vector<std::uint8_t>& bytes,
                                    const std::string& font_label);

} // namespace noc

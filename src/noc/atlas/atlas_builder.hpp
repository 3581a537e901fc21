#pragma once
// A glyph atlas from a font (exact SDF) or from a pack (its models re-inferred by batch-fused
// inference), with the font's line metrics and kerning: what `noc atlas` writes.
#include "noc/atlas/atlas_fields.hpp"
#include "noc/atlas/atlas_layout.hpp"
#include "noc/atlas/kerning_pairs.hpp"
#include "noc/atlas/line_metrics.hpp"
#include "noc/export/noc_atlas_export.h"
#include "noc/font/font_face.hpp"

#include <string>
#include <vector>

namespace noc {

struct NOC_ATLAS_EXPORT Atlas {
    std::string font_family;
    AtlasLayout layout;
    AtlasImages images;
    LineMetrics metrics; // font units
    std::vector<KerningPair> kerning;
    bool kerning_truncated = false;
};

struct NOC_ATLAS_EXPORT AtlasOptions {
    AtlasSettings settings;
    bool kerning = true;
};

// Every character of `chars` must be in the font (MissingGlyph otherwise); blank glyphs
// (spaces) get an advance and no box, and the space is added when the font has one. The fields
// are of options.settings.type: sdf by the exact SDF kernel, psdf/msdf/mtsdf by the
// multi-channel one (msdf_fields.hpp). Layout and settings are checked before device work.
NOC_ATLAS_EXPORT Atlas atlas_from_font(Runtime& runtime, const FontFace& font,
                                       const std::vector<char32_t>& chars,
                                       const AtlasOptions& options);

// The pack's glyphs (all of them and the space for an empty `chars`, else those characters,
// each of which the pack must hold unless the font's glyph for it is blank: a space gets its
// advance and no box), with the font the pack was baked from: the font gives the ink bounds,
// the metrics and the kerning and must agree with the pack (units per em, glyph index and
// advance of every glyph; InvalidArgument otherwise); the pack gives the fields. The space is
// added to `chars` as atlas_from_font does. The pack's models hold the true distance only:
// psdf, msdf and mtsdf take their colour channels from the font's outlines (mtsdf its alpha
// from the models).
NOC_ATLAS_EXPORT Atlas atlas_from_pack(Runtime& runtime, const NocPack& pack, const FontFace& font,
                                       const std::vector<char32_t>& chars,
                                       const AtlasOptions& options, PoolBackend backend);

} // namespace noc

#pragma once
// A font's line metrics as atlas metadata needs them, in font units (y up), from HarfBuzz's
// OpenType metrics (OS/2 typographic values where the font asks for them, else hhea).
#include "noc/export/noc_atlas_export.h"

#include <string>

namespace noc {

struct NOC_ATLAS_EXPORT LineMetrics {
    double units_per_em = 0;
    double ascender = 0, descender = 0; // descender negative below the baseline
    double line_height = 0;             // ascender - descender + line gap
    double underline_y = 0, underline_thickness = 0;
};

class ShapingFont;
NOC_ATLAS_EXPORT LineMetrics line_metrics(const ShapingFont& font);

} // namespace noc

#pragma once
// Baking one font into a NocPack: shared by `noc bake` and `noc eval`.
#include "noc/model_error.hpp"
#include "noc/nocpack.hpp"
#include "noc/prepared_glyph.hpp"
#include "noc/trainer.hpp"

#include <vector>

namespace noc::cli {

struct BakeOutput {
    NocPack pack;
    std::vector<ModelErrorReport> errors; // per glyph (empty when not measured)
    double train_seconds = 0;
};

// group: glyphs trained per launch set (0 = all at once). The glyphs must come from `font`.
BakeOutput bake_font(Runtime& runtime, const FontFace& font,
                     const std::vector<PreparedGlyph>& glyphs, const TrainSettings& settings,
                     int group, bool measure_errors);

void print_error_summary(const char* label, const ModelErrorReport& r);

} // namespace noc::cli

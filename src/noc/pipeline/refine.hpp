#pragma once
// Refining a baked pack with the image phase alone (`noc refine`; docs/design.md, "Image-space
// training"): each glyph's model starts from the pack's parameters and takes the image phase's
// steps against the exact coverage of its outline in the pack's font, with the SDF samples of its
// bake beside them. Masks, fits and metrics stay as they are (the outline does not move).
#include "noc/export/noc_api_export.h"
#include "noc/font/font_face.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/pipeline/bake.hpp"

namespace noc {

struct NOC_API_EXPORT RefineOptions {
    ImagePhaseSettings image; // iterations > 0
    int group = 0;            // glyphs per launch set; 0 = all at once
};

// The refined copy of `pack`. Throws, before any work, when the pack records no training
// settings, when `font` lacks one of its glyphs or fits it differently from the pack (another
// font), or when the settings are out of range.
NOC_API_EXPORT NocPack refine_pack(Runtime& runtime, const NocPack& pack, const FontFace& font,
                                   const RefineOptions& options,
                                   const BakeProgressFn& progress = {});

// The note a pack keeps of its image phase ("1000 iterations, weight 1, lr 0.001 x 0.1, ...").
NOC_API_EXPORT std::string image_phase_note(const ImagePhaseSettings& settings);

} // namespace noc

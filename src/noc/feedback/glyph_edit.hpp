#pragma once
// Edit feedback for one glyph (docs/design.md, "Edit feedback"; the paper's manipulation
// feedback): a target image of the glyph's frame drives L = w_rec L_rec + w_image L_image back
// through the render path into the texture (`texture` mode: the pool's texels, immediate and not
// persistent) or on through the network into the glyph's model in the cache (`cache` mode:
// persistent, any size). L_image is smooth L1 between the render and the target; L_rec is smooth
// L1 between the texture and a target field: the glyph's own texture where the target agrees
// with it, the target's signed distance (sdf/coverage_distance.hpp) where it does not — so the
// edit can move an outline far from where the render has gradient, and the outline stays where
// the edit does not speak.
#include "noc/export/noc_core_export.h"
#include "noc/feedback/edit_frame.hpp"
#include "noc/feedback/edit_settings.hpp"
#include "noc/pack/nocpack.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT EditProgress {
    int iteration = 0, iterations = 0;
    std::uint32_t glyphs = 0;
    double loss = 0, image_loss = 0, rec_loss = 0, anchor_loss = 0; // means over the glyphs
    double elapsed_s = 0;
};

struct NOC_CORE_EXPORT EditResult {
    double psnr_before = 0, psnr_after = 0; // the render against the target, dB
    double seconds = 0;                     // the feedback loop
    double seconds_per_step = 0;
    double first_loss = 0, last_loss = 0;
    std::vector<float> texture; // texture mode: the edited grid² texture, top row first
};

// One glyph of a batch edit: the model to edit, its target image (render_size² coverage) and
// optionally L_rec's target field (grid² normalised SDF values; empty: the glyph's own texture
// where the target agrees with it, the target's signed distance elsewhere).
struct NOC_CORE_EXPORT EditTarget {
    std::uint32_t glyph = 0;
    std::vector<float> image;
    std::vector<float> field;
};

struct NOC_CORE_EXPORT EditBatchResult {
    std::vector<double> psnr_before, psnr_after; // per target
    double seconds = 0, seconds_per_step = 0;
    double first_loss = 0, last_loss = 0; // means over the glyphs
    std::vector<float> textures;          // texture mode: targets × grid², top row first
};

// The glyph of `pack` an edit of one glyph means: the one for `codepoint`, or with
// glyph_index >= 0 the one with that glyph index (a ligature baked with --closure has no
// character). Throws MissingGlyph ("<pack_label>: the pack has no U+0041") when there is none.
NOC_CORE_EXPORT std::uint32_t find_edit_glyph(const NocPack& pack, char32_t codepoint,
                                              long glyph_index, const std::string& pack_label);

// Edits model `glyph` of `pack` towards `target` (render_size² coverage values, 1 = ink, top
// row first). Cache mode rewrites that glyph's parameters and mask in `pack` (every other glyph
// stays bit-identical); texture mode leaves `pack` as it is and returns the texture. Throws
// InvalidArgument on a glyph out of range or a target of the wrong size or with values outside
// [0, 1], before any work.
NOC_CORE_EXPORT EditResult
edit_glyph(Runtime& runtime, NocPack& pack, std::uint32_t glyph,
           NOC_CORE_EXPORT const std::vector<float>& target, const EditSettings& settings,
           NOC_CORE_EXPORT const std::function<void(const EditProgress&)>& progress = {});

// The same for several glyphs at once (distinct glyphs of `pack`): one launch per stage for all
// of them, each glyph's result independent of the others (fixed-order sums, no atomics).
NOC_CORE_EXPORT EditBatchResult
edit_glyphs(Runtime& runtime, NocPack& pack, const std::vector<EditTarget>& targets,
            NOC_CORE_EXPORT const EditSettings& settings,
            NOC_CORE_EXPORT const std::function<void(const EditProgress&)>& progress = {});

} // namespace noc

#pragma once
// The settings of an edit (docs/design.md, "Edit feedback"): mode, loss weights, the learning
// rate's schedule, the grid and frame.
#include "noc/export/noc_core_export.h"
#include "noc/model/lr_schedule.hpp"
#include "noc/model/training_settings.hpp"

#include <string>

namespace noc {

enum class EditMode { Cache, Texture };
// "cache" / "texture"; throws InvalidArgument.
NOC_CORE_EXPORT EditMode parse_edit_mode(const std::string& name);

// The default learning rates of the two forms of edit: a glyph against its target at 512 px; a
// scene, whose glyphs are small in its frame (a few pixels per texel at most), smaller steps.
constexpr double kGlyphEditLr = 1e-2;
constexpr double kSceneEditLr = 2e-3;

struct NOC_CORE_EXPORT EditSettings {
    EditMode mode = EditMode::Cache;
    int iterations = 300;
    double image_weight = 1.0; // w_image
    double rec_weight = 1.0;   // w_rec
    // Cache mode: L_rec also on the pack's own grid (its texel centres, where a texture at the
    // pack's size is inferred), with this weight — the edit grid alone leaves those values free to
    // drift by what a 512 render cannot see but a 64-texel texture magnified 8× shows.
    double anchor_weight = 1.0;
    // Adam's learning rate, decayed exponentially to lr * lr_final over the iterations (large
    // steps reach texels far from the old outline, small ones settle the edges); 0: the form's
    // default (kGlyphEditLr, kSceneEditLr).
    double lr = 0;
    double lr_final = 0.1;
    double huber_beta = 1.0; // both losses (PyTorch's default, as training)
    // Texels of the grid the edit infers and renders (as `noc eval --infer-size`): one texel per
    // pixel of the target by default.
    int grid = 512;
    int render_size = 512; // the target's side: the frame `noc eval` renders a glyph in
    // Where the target's field and the glyph's texture differ by less than this (in texels of
    // the pack's grid), L_rec keeps the glyph's own texture.
    double agree_texels = 0.1;
    // Scene edits (cache mode): the texels the network may change are the pack's band widened by
    // this many texels; beyond them a texture keeps its interior and exterior values, as
    // batch-fused inference writes them (the network is unconstrained far from the outline).
    int scene_band_texels = 2;
    AdamSettings adam;
    int report_every = 25;
    void validate() const; // throws InvalidArgument naming the setting
    // Adam's learning rate at each step of an edit of that form (a scene edit or a glyph's).
    LrSchedule schedule(bool scene) const;
};

} // namespace noc

#pragma once
// Edit feedback on a frame (docs/design.md, "Edit feedback"; the paper's manipulation feedback
// through the graphics pipeline): a target frame of a scene drives
// L = w_image L_image + w_rec L_rec back through the real-time rasterizer (every instance of
// every glyph that covers a pixel, effects included) into the textures of the glyphs the scene
// draws — and, in `cache` mode, on through the network into their models. L_image is smooth L1
// over the frame's premultiplied RGBA, a mean over pixels; L_rec keeps each glyph's texture where
// the frame does not speak (its texels against the texture the pack infers now).
#include "noc/export/noc_core_export.h"
#include "noc/feedback/glyph_edit.hpp"
#include "noc/render/scene.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace noc {

// Different glyphs one scene edit fine-tunes at once (one texture pool page).
constexpr std::uint32_t kMaxSceneEditGlyphs = 2048;

struct NOC_CORE_EXPORT SceneEditResult {
    std::uint32_t glyphs = 0;               // distinct glyphs the scene draws (all edited)
    double psnr_before = 0, psnr_after = 0; // the frame as `noc scene` draws it vs the target
    double first_loss = 0, last_loss = 0;   // the objective at the first and last step
    double seconds = 0, seconds_per_step = 0;
    double backward_seconds_per_step = 0; // the rasterizer's backward pass alone (device)
    std::vector<std::uint32_t> frame;     // the frame after the edit, RGBA8 as read_frame()
};

// Scene texture t is glyph t of `pack`; target: the scene's frame, RGBA8 packed as
// Rasterizer::read_frame(). Cache mode rewrites the drawn glyphs' parameters and masks in `pack`
// (every other glyph stays bit-identical); texture mode leaves `pack` as it is (the result's
// frame shows the edit). Uses settings' mode, iterations, weights, learning rate and Adam; the
// grid is the pack's texture size (what the rasterizer samples). Throws InvalidArgument before
// any work on a texture out of range, a target of the wrong size or a scene with no instance.
NOC_CORE_EXPORT SceneEditResult
edit_scene(Runtime& runtime, NocPack& pack, const Scene& scene,
           NOC_CORE_EXPORT const std::vector<std::uint32_t>& target, const EditSettings& settings,
           NOC_CORE_EXPORT const std::function<void(const EditProgress&)>& progress = {});

} // namespace noc

#pragma once
// The frame an edit works in (docs/design.md, "Edit feedback"): the render settings of a pack's
// glyph as `noc eval` draws it, the glyph's render at a grid size, and L_rec's target field.
#include "noc/export/noc_core_export.h"
#include "noc/feedback/edit_settings.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/render/render_reference.hpp"
#include "noc/runtime/runtime.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// k in texels of the pack's grid, the pack's spread: as the evaluation renders.
NOC_CORE_EXPORT RenderSettings pack_render_settings(const NocPack& pack, int render_size);

// L_rec's target on the edit grid (settings.grid²): the glyph's own texture `own` where the
// target image's signed distance agrees with it (within settings.agree_texels), that distance,
// normalised, where it does not.
NOC_CORE_EXPORT std::vector<float> edit_rec_target(const NocPack& pack,
                                                   const std::vector<float>& own,
                                                   const std::vector<float>& target,
                                                   const EditSettings& settings);

// The render of model `glyph` of `pack` as `noc eval --infer-size infer_size` draws it:
// batch-fused inference (coarse to fine), then the render path at render_size pixels.
NOC_CORE_EXPORT std::vector<float> render_pack_glyph(Runtime& runtime, const NocPack& pack,
                                                     std::uint32_t glyph, int infer_size,
                                                     int render_size);

// A texture-mode result (settings.grid² texels) rendered in the glyph's frame.
NOC_CORE_EXPORT std::vector<float> render_edited_texture(Runtime& runtime, const NocPack& pack,
                                                         const std::vector<float>& texture,
                                                         const EditSettings& settings);

} // namespace noc

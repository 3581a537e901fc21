#pragma once
// Masks for inference at another size than the trained one (re-inference, coarse to fine).
#include "noc/export/noc_base_export.h"

#include <cstdint>
#include <vector>

namespace noc {

// Nearest-neighbour resampling of masks (models × from² bytes) to a to×to grid.
NOC_BASE_EXPORT std::vector<std::uint8_t> resample_masks(const std::vector<std::uint8_t>& masks,
                                                         int from, int to);

// Masks for re-inference at `to` texels from the textures already inferred at `from`: a texel
// stays in the band only where the bilinear value of the coarse texture is within `near_sdf` of
// the outline value 0.5 (and the coarse mask is band there); elsewhere it is interior or
// exterior by that value. The coarse texture is reliable away from the outline, where the
// network saw few samples; renders saturate there anyway (k >= 1 / (4 r near_sdf)).
NOC_BASE_EXPORT std::vector<std::uint8_t> refine_masks(const std::vector<float>& textures,
                                                       const std::vector<std::uint8_t>& masks,
                                                       int from, int to, double near_sdf);

// The three-state masks of textures inferred with every texel through the network (edited
// glyphs, docs/design.md "Edit feedback"): band where a value lies strictly inside (0, 1) or an
// 8-neighbour's does (the band of an exact SDF reaches a texel past where it saturates);
// elsewhere interior at >= 0.5, exterior below. textures: models × size² values.
NOC_BASE_EXPORT std::vector<std::uint8_t> masks_from_field(const std::vector<float>& textures,
                                                           int size);

// The masks with their bands widened by `texels` (Chebyshev distance): a texel within that
// many texels of a band texel becomes band, so an edit can move an outline that far while the
// texels beyond stay interior or exterior. masks: models × size² bytes.
NOC_BASE_EXPORT std::vector<std::uint8_t> widen_band(const std::vector<std::uint8_t>& masks,
                                                     int size, int texels);

} // namespace noc

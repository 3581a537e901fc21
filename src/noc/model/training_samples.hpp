#pragma once
// Training samples (docs/design.md, "Training"), drawn once per glyph with exact targets from the
// SDF kernel:
//  - centres: every band texel centre of the S×S grid (exactly what inference reads);
//  - near:    points on the visible curves (chosen by length) moved by a random offset, half
//             of them within `near_offset` texels of the outline (where renders are decided),
//             half anywhere in the band;
//  - band:    uniform points inside the band texels of the mask.
// Positions are stored in the unit square; targets are normalised sdf values.
#include "noc/export/noc_core_export.h"
#include "noc/model/training_settings.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT TrainingSamples {
    std::vector<float> samples; // (x, y, sdf, 0) per sample, all glyphs back to back
    // Per glyph: first sample, then the counts of the centres, near and band sections.
    std::vector<std::uint32_t> info; // 4 per glyph
};

// `grids` are the exact S×S grids of `shapes` (for the mask); seeds[g] seeds glyph g.
NOC_CORE_EXPORT TrainingSamples build_training_samples(
    SdfSampler& sampler, const DeviceShapes& device_shapes,
    const std::vector<const PreparedShape*>& shapes, const std::vector<SdfGrid>& grids,
    double spread, const std::vector<std::uint64_t>& seeds, const SampleSettings& settings = {});

} // namespace noc

#pragma once
// The image phase's samples (docs/design.md, "Image-space training"): for each glyph, the pixel
// centres of its frames at the display size and at random sizes where the outline's exact area
// coverage is neither 0 nor 1, and their neighbours, each with that coverage as its target and
// the slope 2 r k that turns a normalised SDF value into the pixel's opacity at k pixels per
// texel. Positions in the unit square (y up), as the SDF sections store them.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/prepared_shape.hpp"
#include "noc/model/training_settings.hpp"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_BASE_EXPORT PixelSamples {
    std::vector<float> pixels;       // (x, y, coverage, slope) per pixel, glyphs back to back
    std::vector<std::uint32_t> info; // per glyph: first pixel, count
};

// A frame of `size` pixels covers the texel square [0, tex_size]² of a glyph (as noc eval
// renders one); seeds[g] draws glyph g's random sizes and its subset beyond max_pixels.
NOC_BASE_EXPORT PixelSamples build_pixel_samples(const std::vector<const PreparedShape*>& shapes,
                                                 int tex_size, double spread,
                                                 const std::vector<std::uint64_t>& seeds,
                                                 const ImagePhaseSettings& settings);

// The frame sizes of a glyph: the display size first, then settings.random_sizes drawn from
// [display / 2, 2 display] with `seed`.
NOC_BASE_EXPORT std::vector<int> pixel_frame_sizes(const ImagePhaseSettings& settings,
                                                   std::uint64_t seed);

} // namespace noc

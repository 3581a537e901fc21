#pragma once
// The vector reference (docs/design.md, "Evaluation"): the anti-aliased area coverage of the filled
// outline at every pixel of an image that covers the texel square [0, S]², top row first. Coverage
// is exact along x (each sub-scanline's filled intervals are integrated analytically) and sampled
// with `subrows` evenly spaced sub-scanlines per pixel in y (256 by default, finer than the 16×16
// supersampling the evaluation asks for). Nonzero or even-odd, per the shape.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/prepared_shape.hpp"

#include <vector>

namespace noc {

NOC_BASE_EXPORT std::vector<float> coverage_reference(const PreparedShape& shape, int tex_size,
                                                      int out_w, int out_h, int subrows = 256);

} // namespace noc

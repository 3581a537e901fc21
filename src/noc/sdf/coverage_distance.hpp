#pragma once
// Signed distance from a coverage image (an edit's target, docs/design.md "Edit feedback"): an
// image whose edges are antialiased over about one pixel, as the render path draws them
// (coverage = clamp(d + 0.5, 0, 1) for d the signed distance in pixels), read back into the
// signed distance at every pixel centre, positive inside, in pixels.
#include "noc/export/noc_base_export.h"

#include <vector>

namespace noc {

// coverage: width × height values in [0, 1], top row first. Pixels with partial coverage keep
// d = c - 0.5 (exact for straight edges); the others take the smallest |q - p| -+ d_p over the
// partial pixels p and the crossings of 0.5 between neighbours (Gustavson's anti-aliased
// distance transform, by brute force over nearby points), capped at max_distance. Measured: within
// 0.13 px of the exact distance beside a disc, within 0.4 px beside a convex corner (no partial
// pixel lies on the corner's normal), exact inside the one-pixel ramp. Throws InvalidArgument on
// sizes out of range (1..8192) or non-finite values.
NOC_BASE_EXPORT std::vector<float> coverage_signed_distance(const std::vector<float>& coverage,
                                                            int width, int height,
                                                            double max_distance);

} // namespace noc

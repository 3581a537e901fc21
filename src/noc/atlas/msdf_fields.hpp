#pragma once
// The boxes' multi-channel fields (docs/design.md, "Atlas types"): psdf, msdf and mtsdf from a
// font's outlines. Each glyph's outline in box pixels is edge-coloured on the host
// (geometry/edge_colouring.hpp; psdf: every edge white), prepared, and measured on the device
// by kernels/sdf/msdf.cl (the C++ twin: sdf/msdf_reference.hpp); msdf and mtsdf then get
// msdfgen's clash correction (correct_msdf_clashes) and every channel the `sdf` encoding
// 0.5 + d / pxrange, clamped. mtsdf's alpha is the true signed distance.
#include "noc/atlas/atlas_fields.hpp"
#include "noc/export/noc_atlas_export.h"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_ATLAS_EXPORT ColouredBoxShape {
    PreparedShape shape;                 // box pixels, as box_shape
    std::vector<std::uint32_t> channels; // segment_channels, one per segment
};

// Glyph g's outline in box pixels, coloured (every edge white when `white`) and prepared: the
// outline is first prepared and its visible pieces chained into the filled region's boundary
// (geometry/visible_outline.hpp), which is coloured and prepared again, so overlapping
// contours' crossings are corners; when the pieces do not chain, the source contours.
NOC_ATLAS_EXPORT ColouredBoxShape coloured_box_shape(const AtlasLayout& layout, const AtlasGlyph& g,
                                                     const Shape& font_shape, bool white);

// Fields of the layout's type (psdf, msdf or mtsdf; InvalidArgument for sdf): shapes[i] is
// glyph i's coloured_box_shape (empty for glyphs without a box). One launch of msdf_points
// per about 4M pixels.
NOC_ATLAS_EXPORT AtlasImages msdf_atlas_fields(Runtime& runtime, const AtlasLayout& layout,
                                               const std::vector<ColouredBoxShape>& shapes);
// The plain C++ twin (double precision msdf_reference, the same correction and encoding).
NOC_ATLAS_EXPORT AtlasImages
msdf_atlas_fields_reference(const AtlasLayout& layout, const std::vector<ColouredBoxShape>& shapes);

// msdfgen's original error correction (msdfErrorCorrection, 2016): a texel clashes with a
// horizontal or vertical neighbour when, of the three channel pairs sorted by how much they
// differ, the middle pair differs by at least `threshold` (msdfgen's 1.001 pixels of distance,
// as encoded values: 1.001 / pxrange), the neighbour is not already equalised, and the texel is
// the pair's one farther from the edge; every clashing texel is set to its median in all three
// channels. Then the same over diagonal neighbours with twice the threshold. box: width ×
// height texels of `channels` (3 or 4; the fourth untouched) values, unclamped encodings
// 0.5 + d / pxrange. Returns how many texels it equalised.
NOC_ATLAS_EXPORT std::size_t correct_msdf_clashes(std::vector<float>& box, int width, int height,
                                                  int channels, double threshold);

} // namespace noc

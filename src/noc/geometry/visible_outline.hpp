#pragma once
// The filled region's boundary of a prepared shape as closed contours: its visible pieces
// chained end to start with the fill on one side of all of them, the side most of the source's
// visible pieces have it on (so a font's contours keep their direction and start: TrueType's
// outer contours clockwise, y up, CFF's counter-clockwise). Where contours of the source overlap,
// their crossings become joins of the chained contours (corners the edge colouring then sees, which
// the source contours do not show). For multi-channel fields (atlas/msdf_fields.hpp).
#include "noc/export/noc_base_export.h"
#include "noc/geometry/prepared_shape.hpp"

#include <optional>

namespace noc {

// Pieces' ends are matched within `tolerance` (shape units, > 0) and snapped together. Empty
// when some visible piece's end meets no unused start within it, or more than 64 starts lie
// near one end (the caller falls back to the source contours). Linear in the pieces.
NOC_BASE_EXPORT std::optional<Shape> visible_outline(const PreparedShape& shape, double tolerance);

} // namespace noc

#pragma once
// Edge colouring for multi-channel distance fields, msdfgen's published "simple" method
// (Chlumsky, "Shape decomposition for multi-channel distance fields", 2015): each edge gets a
// colour, a set of the channels R, G, B. A corner is where the outline's direction turns by
// more than `angle_threshold` radians' complement (msdfgen's test: the unit tangents' dot
// product is <= 0 or their cross product exceeds sin(angle_threshold)). Then per contour:
//  - no corner: every edge white (all three channels), the field there is the plain
//    pseudo-distance;
//  - one corner (a teardrop): the edges after it split into three runs coloured c0, white, c1
//    (two distinct colours of cyan, magenta, yellow), so the corner lies between c1 and c0;
//    a contour of one or two edges has them cut in thirds to make those runs;
//  - several corners: the runs between corners cycle cyan -> magenta -> yellow, the last run
//    chosen to differ from both its predecessor and the first run.
// Two distinct colours of {cyan, magenta, yellow} share one channel and differ in two, so every
// corner separates two channels: the median of the three reconstructs it sharp.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/shape.hpp"

#include <cstdint>
#include <vector>

namespace noc {

enum EdgeColour : std::uint8_t {
    kEdgeBlack = 0,
    kEdgeRed = 1,
    kEdgeGreen = 2,
    kEdgeYellow = 3, // red | green
    kEdgeBlue = 4,
    kEdgeMagenta = 5, // red | blue
    kEdgeCyan = 6,    // green | blue
    kEdgeWhite = 7,
};

// msdfgen's default threshold: 3 radians (corners turn by more than about 8 degrees).
constexpr double kDefaultCornerAngle = 3.0;

struct NOC_BASE_EXPORT ColouredShape {
    Shape shape;                      // the input, with the edges of 1- and 2-edge teardrops cut
    std::vector<std::uint8_t> colour; // one EdgeColour per segment, contours in order
};

// Whether the outline turns at a corner from direction a (the end of one edge) to b (the start
// of the next); a and b need not be unit length (zero: no corner).
NOC_BASE_EXPORT bool is_corner(Vec2 a, Vec2 b, double angle_threshold = kDefaultCornerAngle);

NOC_BASE_EXPORT ColouredShape colour_edges(const Shape& shape,
                                           double angle_threshold = kDefaultCornerAngle);

} // namespace noc

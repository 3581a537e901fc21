#pragma once
// Turns a Shape into a PreparedShape (prepared_shape.hpp): cubics become quadratics within a
// bounded distance, quadratics are split at their y extremum, pieces are split wherever two
// cross, touch or overlap, and each piece is classified by the fill on its two sides. The
// distance is measured to visible pieces only, so overlapping contours leave no seam; the
// winding number is taken over all pieces, which still form the original closed contours.
#include "noc/export/noc_base_export.h"
#include "noc/geometry/prepared_shape.hpp"

#include <cstddef>

namespace noc {

struct NOC_BASE_EXPORT PrepareOptions {
    // Largest distance between a cubic and the quadratics that replace it, in shape units.
    // The default suits shapes in texels of a 64×64 grid (1e-4 texel ≈ 1.6e-6 em at the
    // default fit); pass a tolerance in the units of the shape you prepare.
    double cubic_tolerance = 1e-4;
    // Bounds on the work one glyph may ask for (docs/design.md, "Glyph space"): outline
    // segments, curve pieces after cubic conversion and y-monotone splits, split points where
    // contours cross, steps of the crossing search (every pair of pieces the y-sweep visits,
    // plus every step of the recursive search of a pair whose boxes overlap, at most 4096 a
    // pair: contours that nest closely without crossing make that quadratic in the pieces
    // while never reaching max_crossings; counted and checked during the sweep; the most any
    // glyph of the five test fonts takes is about 580 thousand), and piece
    // tests of the visibility pass (each piece's winding on both sides tests the pieces of its
    // horizontal band: many long pieces spanning every band make that quadratic; the band lists
    // may hold a quarter of it). Past one, prepare_shape throws FontData "glyph too complex".
    std::size_t max_segments = 20000;
    std::size_t max_pieces = 100000;
    std::size_t max_crossings = 50000;
    std::size_t max_crossing_search = 20000000;
    std::size_t max_winding_tests = 100000000;
};

// The work prepare_shape did, as counted against PrepareOptions' limits: when it throws "glyph
// too complex", what it had done by then.
struct NOC_BASE_EXPORT PrepareStats {
    std::size_t crossing_search = 0; // pair visits and search steps of the crossing sweep
    std::size_t winding_tests = 0;   // piece tests made by the visibility pass
};

NOC_BASE_EXPORT PreparedShape prepare_shape(const Shape& shape, const PrepareOptions& options = {},
                                            PrepareStats* stats = nullptr);

} // namespace noc

#pragma once
// The plain C++ double-precision twin of kernels/sdf.cl: the exact signed distance of
// SPEC §2 from a prepared shape (texel units), its normalisation and the valid-region mask.
#include "noc/shape_preprocess.hpp"

#include <cstdint>
#include <vector>

namespace noc {

enum class MaskState : std::uint8_t { Exterior = 0, Band = 1, Interior = 2 };

// Where the horizontal line at height y crosses a y-monotone piece: x and the direction
// (+1 upwards). Half-open in y ([low, high)), so a vertex shared by two pieces counts once.
bool ray_crossing(const PreparedSegment& s, double y, double& x, int& dir);

// Winding number of the closed pieces around p (half-open rule in y, so shared vertices
// count once).
int winding_number(const PreparedShape& shape, Vec2 p);
bool is_filled(const PreparedShape& shape, Vec2 p);

// Distance from p to one segment.
double segment_distance(const PreparedSegment& s, Vec2 p);
// Distance from p to the boundary of the filled region (the visible pieces); +inf if none.
double boundary_distance(const PreparedShape& shape, Vec2 p);
// Positive inside. An empty shape gives -inf everywhere.
double signed_distance(const PreparedShape& shape, Vec2 p);

// sdf = clamp(0.5 + d / (2 r), 0, 1)
double normalized_sdf(double d, double spread);
// Exterior for d <= -(r + 1), interior for d >= r + 1, band otherwise.
MaskState mask_state(double d, double spread);

// The centre of the texel in column `col`, row `row` counted from the top, in texel units
// with y up: textures are stored top row first, as images are written.
inline Vec2 texel_centre(int col, int row, int size) {
    return {col + 0.5, size - row - 0.5};
}

struct SdfGrid {
    int size = 0;
    std::vector<float> d;           // size×size, top row first
    std::vector<float> sdf;         // normalised
    std::vector<std::uint8_t> mask; // MaskState values
};

SdfGrid reference_sdf_grid(const PreparedShape& shape, int size, double spread);

} // namespace noc

#include "noc/sdf/texel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace noc {

double normalized_sdf(double d, double spread) {
    return std::clamp(0.5 + d / (2 * spread), 0.0, 1.0);
}

MaskState mask_state(double d, double spread) {
    if (d <= -(spread + 1)) return MaskState::Exterior;
    if (d >= spread + 1) return MaskState::Interior;
    return MaskState::Band;
}

double bilinear_reference(const float* texture, int size, double x, double y) {
    auto at = [&](int col, int row) {
        col = std::clamp(col, 0, size - 1);
        row = std::clamp(row, 0, size - 1);
        return double(texture[static_cast<std::size_t>(row) * size + col]);
    };
    int i0 = static_cast<int>(std::floor(x)), j0 = static_cast<int>(std::floor(y));
    double fu = x - i0, fv = y - j0;
    return (1 - fv) * ((1 - fu) * at(i0, j0) + fu * at(i0 + 1, j0)) +
           fv * ((1 - fu) * at(i0, j0 + 1) + fu * at(i0 + 1, j0 + 1));
}

} // namespace noc

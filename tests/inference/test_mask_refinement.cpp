// Masks re-derived from a field inferred everywhere (edited glyphs).
#include "support/assertions.hpp"

#include "noc/inference/mask_refinement.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace noc;

TEST_CASE("masks_from_field: band where the field is open, a texel past it, else by value",
          "[inference][mask]") {
    const int n = 16;
    // Two models: a vertical edge ramp at column 8 (open over columns 7..9), and all exterior.
    std::vector<float> t(2 * n * n, 0.0f);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            t[r * n + c] = std::clamp(0.5f + 0.4f * static_cast<float>(c - 8), 0.0f, 1.0f);
    std::vector<std::uint8_t> m = masks_from_field(t, n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            INFO("row " << r << " column " << c);
            // Open where 0 < value < 1: columns 7, 8 (0.1, 0.5, 0.9 at 7, 8, 9); one more each
            // side.
            MaskState want = c >= 6 && c <= 10 ? MaskState::Band
                             : c > 10          ? MaskState::Interior
                                               : MaskState::Exterior;
            CHECK(m[r * n + c] == mask_byte(want));
            CHECK(m[n * n + r * n + c] == mask_byte(MaskState::Exterior));
        }
    CHECK(test::error_kind_of([] { masks_from_field(std::vector<float>(10), 4); }) ==
          ErrorKind::InvalidArgument);
}

TEST_CASE("widen_band: every texel within the distance of a band texel joins the band",
          "[inference][mask]") {
    const int n = 12;
    const std::uint8_t I = mask_byte(MaskState::Interior), E = mask_byte(MaskState::Exterior),
                       B = mask_byte(MaskState::Band);
    // Model 0: one band texel at (5, 3) in an interior; model 1: no band at all.
    std::vector<std::uint8_t> m(2 * n * n, E);
    std::fill(m.begin(), m.begin() + n * n, I);
    m[5 * n + 3] = B;
    std::vector<std::uint8_t> w = widen_band(m, n, 2);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            bool near = std::abs(r - 5) <= 2 && std::abs(c - 3) <= 2;
            CHECK(w[r * n + c] == (near ? B : I));
            CHECK(w[n * n + r * n + c] == E);
        }
    CHECK(widen_band(m, n, 0) == m);
    CHECK_THROWS(widen_band(m, n - 1, 1));
    CHECK_THROWS(widen_band(m, n, -1));
}

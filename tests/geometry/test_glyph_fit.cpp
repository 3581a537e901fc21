// fit_glyph: a glyph's exact box scaled into the texture, the margin kept on every side, and
// centred; values worked by hand.
#include "noc/geometry/glyph_fit.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

using namespace noc;

TEST_CASE("a glyph's box fills the texture but for the margin on each side, centred",
          "[geometry][fit]") {
    Bounds b; // 200 x 100 font units
    b.x0 = 100;
    b.y0 = -20;
    b.x1 = 300;
    b.y1 = 80;
    b.valid = true;
    const GlyphFit f = fit_glyph(b, 64, 4);
    CHECK(f.scale == Approx(56.0 / 200)); // the longer side spans 64 - 2 * 4 texels
    const Vec2 lo = f.to_texel({100, -20}), hi = f.to_texel({300, 80});
    CHECK(lo.x == Approx(4.0));
    CHECK(hi.x == Approx(60.0));
    CHECK(lo.y == Approx(32.0 - 14.0)); // 100 units are 28 texels, about the centre
    CHECK(hi.y == Approx(32.0 + 14.0));
    // An empty glyph: scale 1, its origin at the square's centre.
    const GlyphFit e = fit_glyph(Bounds{}, 64, 4);
    CHECK(e.scale == 1.0);
    CHECK(e.offset.x == 32.0);
    CHECK(e.offset.y == 32.0);
    CHECK_THROWS_AS(fit_glyph(b, 64, 32), Error); // no room left
}

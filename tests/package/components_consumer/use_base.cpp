// noc::base: geometry and the random stream, no other library.
#include "common.hpp"
#include "noc/geometry/shape.hpp"
#include "noc/runtime/random.hpp"

int run(const std::string&, const std::string&, const std::string&) {
    noc::Shape shape;
    noc::add_polygon(shape, {{0, 0}, {2, 0}, {2, 1}});
    const noc::Bounds b = noc::exact_bounds(shape);
    noc::SplitMix64 random(1);
    std::printf("base: bounds %g x %g, random %g\n", b.x1 - b.x0, b.y1 - b.y0, random.uniform());
    return b.x1 - b.x0 == 2 ? 0 : 1;
}

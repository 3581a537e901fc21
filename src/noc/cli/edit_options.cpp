#include "noc/cli/edit_options.hpp"

namespace noc::cli {

EditSettings edit_options(const Args& args) {
    EditSettings s;
    s.iterations = static_cast<int>(args.get_int("--iterations", s.iterations, 1, 1000000));
    s.image_weight = args.get_double("--image-weight", s.image_weight, 0, 1e6);
    s.rec_weight = args.get_double("--rec-weight", s.rec_weight, 0, 1e6);
    s.anchor_weight = args.get_double("--anchor-weight", s.anchor_weight, 0, 1e6);
    s.lr = args.get_double("--lr", 0, 0, 10);
    s.grid = static_cast<int>(args.get_int("--grid", s.grid, 8, 2048));
    if (s.image_weight == 0 && s.rec_weight == 0)
        Args::fail("--image-weight and --rec-weight are both 0: nothing to minimise");
    return s;
}

} // namespace noc::cli

// text_origin PACK FONT TEXT SIZE PADDING: where `noc render` puts the text's baseline in its
// image, and the image's size: "origin_x origin_y width height" in pixels (y down), from the
// same layout the renderer uses (layout_text and TextRenderer's frame). For the atlas reader's
// comparison with `noc render` (tests/cli/cli_atlas.cmake).
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/text/text_layout.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
    if (argc != 6) {
        std::fprintf(stderr, "usage: text_origin PACK FONT TEXT SIZE PADDING\n");
        return 2;
    }
    try {
        noc::NocPack pack = noc::read_nocpack(argv[1]);
        noc::TextStyle style;
        style.size_px = static_cast<float>(std::atof(argv[4]));
        const float padding = static_cast<float>(std::atof(argv[5]));
        noc::TextLayout lay = noc::layout_text(argv[2], 0, pack, argv[3], style);
        std::printf("%.6f %.6f %d %d\n", padding - lay.x0, padding - lay.y0,
                    static_cast<int>(std::ceil(lay.x1 - lay.x0) + 2 * padding),
                    static_cast<int>(std::ceil(lay.y1 - lay.y0) + 2 * padding));
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "text_origin: %s\n", e.what());
        return 1;
    }
}

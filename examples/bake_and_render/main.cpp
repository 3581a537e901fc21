// Bakes "Neuro" from a font into neural outline caches and renders it through the real-time
// renderer into a PNG: the library calls `noc bake` and `noc render` make.
#include "noc/noc.hpp"

#include <cstdio>

int main(int argc, char** argv) try {
    const std::string font_file = argc > 1 ? argv[1] : "EBGaramond-Regular.ttf";
    const std::string out = argc > 2 ? argv[2] : "neuro.png";
    noc::Runtime runtime; // the first GPU, else the first CPU device (or $NOC_DEVICE)
    noc::FontFace font(font_file);
    noc::BakeOptions options;
    options.training.iterations = 300; // a quick bake; the paper trains 3000
    noc::NocPack pack = noc::bake(runtime, font, noc::parse_char_set("Neuro"), options).pack;
    noc::TextRenderer renderer(runtime, {pack}, font_file);
    noc::TextStyle style;
    style.size_px = 128;
    noc::write_png(out, renderer.render("Neuro", style));
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "bake_and_render: %s\n", e.what());
    return 1;
}

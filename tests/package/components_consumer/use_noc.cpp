// noc::noc: renders a word from the pack on the default device and writes it as a PNG.
#include "common.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/pipeline/text_renderer.hpp"
#include "noc/runtime/runtime.hpp"

int run(const std::string& pack, const std::string& font, const std::string& out) {
    noc::Runtime runtime;
    noc::TextRenderer renderer(runtime, {noc::read_nocpack(pack)}, font);
    noc::TextStyle style;
    style.size_px = 32;
    const noc::Rgba8Image frame = renderer.render("abc", style);
    std::size_t inked = 0;
    for (std::uint32_t p : frame.pixels)
        inked += (p & 0xff) > 128; // red: the text is white, the frame black
    noc::write_png(out + "/use_noc.png", frame);
    std::printf("noc: rendered %d x %d, %zu pixels inked\n", frame.width, frame.height, inked);
    return inked > 20 ? 0 : 1;
}

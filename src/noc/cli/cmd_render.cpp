// noc render: text in baked fonts through the real-time renderer (pipeline/text_renderer.hpp)
// into an RGBA8 PNG.
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/cli/pack_files.hpp"
#include "noc/cli/style_options.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/text_renderer.hpp"

#include <cstdio>

namespace noc::cli {

int cmd_render(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"--text", "--size", "--color", "--background", "-o", "--out", "--font", "--face",
               "--padding", "--features", "--device", "--backend", "--outline", "--glow",
               "--shadow"},
              {});
    if (args.positional().empty()) Args::fail("noc render: give at least one PACK");
    if (!args.has("--text")) Args::fail("noc render: --text is required");
    std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (!out.empty()) require_image_extension(out, ".png"); // a PNG frame, named so
    if (out.empty()) Args::fail("noc render: -o FILE.png is required");
    TextStyle style;
    style.size_px = static_cast<float>(args.get_int("--size", 64, 1, 4096));
    parse_color(args.get("--color", "#FFFFFF"), style.color, "--color");
    style.features = args.get("--features");
    FrameStyle frame;
    parse_color(args.get("--background", "#000000"), frame.background, "--background");
    frame.padding = static_cast<float>(args.get_int("--padding", 16, 0, 4096));
    parse_effect_options(args, frame.effects);
    TextRendererOptions options;
    const int face = static_cast<int>(args.get_int("--face", 0, 0, 65535));

    std::vector<NocPack> packs = read_packs(args.positional());
    const std::string& pack_path = args.positional()[0];
    // The font: --font, else the one embedded in the pack, else one beside it; verified by hash.
    const std::string font = find_pack_font(packs[0], pack_path, args.get("--font"));
    std::vector<std::string> inputs = args.positional();
    if (!font.empty()) inputs.push_back(font);
    PendingOutput image_file(out, inputs);
    ShapingFont shaping = open_pack_font(packs[0], pack_path, font, face);
    Runtime rt(args.get("--device"));
    options.backend = parse_pool_backend(args.get("--backend"), rt.info());
    TextRenderer renderer(rt, std::move(packs), std::move(shaping), options);
    Rgba8Image image = renderer.render(args.get("--text"), style, frame);
    write_png(image_file, image);
    const TextRenderTimings& t = renderer.timings();
    std::printf("device: %s\n%zu glyphs, %dx%d -> %s (inference %.1f ms, frame %.1f ms)\n",
                rt.info().name.c_str(), renderer.glyphs().glyphs.size(), image.width, image.height,
                out.c_str(), t.inference_s * 1e3, t.frame.total_s * 1e3);
    return 0;
}

} // namespace noc::cli

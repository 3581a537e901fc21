// The `noc` command line: dispatches the subcommand and turns every library error into one
// clear message on stderr and a non-zero exit.
#include "noc/cli/commands.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/version.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

namespace noc::cli {

namespace {

const char* kUsage =
    "usage: noc <command> [options]\n"
    "\n"
    "commands:\n"
    "  devices                       list OpenCL platforms and devices\n"
    "  sdf FONT... --chars CHARS --out DIR [--size 64] [--render 512] [--face N] [--device D]\n"
    "                                exact SDF textures (and renders) of glyphs\n"
    "  bake FONT -o FILE.nocpack [--chars CHARS] [--charset FILE] [--closure TEXT]\n"
    "       [--glyphs 3-120] [--all-glyphs] [--skip-missing] [--no-embed-font]\n"
    "       [--iterations 3000] [--batch 16384] [--seed N]\n"
    "       [--group N] [--face N] [--lr X] [--mix C,N,B] [--samples 32768,16384] [--device D]\n"
    "       [--levels 4] [--features 2] [--base-resolution 16] [--level-scale 1.5]\n"
    "       [--log2-table-size 14] [--hidden 64] [--hidden-layers 2] [--model auto|large]\n"
    "       [--image-loss] [--image-iterations 1000] [--image-weight 0.005] [--image-lr 0.001]\n"
    "       [--image-pixels 0.5] [--image-size 512] [--image-random-sizes 2]\n"
    "                                train one neural outline cache per glyph into a pack\n"
    "  info FILE.nocpack [--glyphs]  what a pack holds (its glyphs, model and font)\n"
    "  infer FILE.nocpack --out DIR [--size N] [--device D]\n"
    "                                every glyph's inferred texture (PNG 16-bit, EXR)\n"
    "  eval --fonts FONT... --out DIR [--packs PACK...] [--chars A-Za-z0-9] [--iterations N]\n"
    "       [--infer-size 64] [--backend auto|image|buffer] [--word Neuro]\n"
    "                                offline evaluation (the paper's Table 1) with metrics.json\n"
    "  render PACK... --text TEXT -o OUT.png [--size 64] [--color #RRGGBB] [--background ...]\n"
    "       [--font FILE] [--features -liga,...]\n"
    "                                text shaped with HarfBuzz (--font, else the pack's own font,\n"
    "                                else one beside it), through the real-time renderer\n"
    "  scene --packs PACK... --instances N -o OUT.png [--seed S] [--min-size 8] [--max-size 64]\n"
    "       [--width 1920] [--height 1080] [--frames N] [--no-rotation] [--backend ...]\n"
    "       [--outline PX[,#color]] [--glow PX[,#color]] [--shadow DX,DY[,SOFT][,#color]]\n"
    "                                a benchmark scene of N random glyph instances at 1080p\n"
    "  edit PACK (--char C | --glyph INDEX) --target TARGET.png -o OUT.nocpack [--iterations 300]\n"
    "       [--mode cache|texture] [--image-weight 1] [--rec-weight 1] [--anchor-weight 1]\n"
    "       [--lr X] [--grid 512]\n"
    "                                fine-tune one glyph so its render matches TARGET\n"
    "  edit PACK --scene [scene's options] --target FRAME.png -o OUT.nocpack [--iterations 300]\n"
    "       [--mode cache|texture] [--image-weight 1] [--rec-weight 1] [--lr 0.002]\n"
    "                                fine-tune every glyph of a scene so its frame matches FRAME\n"
    "  refine PACK -o OUT.nocpack [--iterations 1000] [--weight 0.005] [--edge-weight 5]\n"
    "       [--lr 0.001] [--pixels 0.5] [--size 512] [--random-sizes 2] [--target coverage|sdf]\n"
    "       [--group N] [--font FILE] [--device D]\n"
    "                                the image phase on a baked pack: crisp at display sizes\n"
    "  atlas (PACK | FONT) -o ATLAS.png --json ATLAS.json [--size 32] [--pxrange 4] [--padding 0]\n"
    "       [--fnt F.fnt] [--bmfont-json F.json] [--format png8|png16|exr] [--yorigin bottom|top]\n"
    "       [--chars CHARS] [--max-page 2048] [--font FILE] [--no-kerning]\n"
    "                                an SDF glyph atlas with msdf-atlas-gen / BMFont metadata\n"
    "\n"
    "--chars takes UTF-8 text and ranges such as A-Z; --device takes an index or a name\n"
    "substring (default: $NOC_DEVICE, else the first GPU, else the first CPU device).\n";

// The usage lines of one command (its blocks in kUsage: the line naming it and those indented
// under it), for `noc <command> --help`; empty for an unknown command.
std::string command_usage(const std::string& cmd) {
    std::string out, usage = kUsage;
    bool in = false;
    for (std::size_t pos = 0; pos < usage.size();) {
        std::size_t end = usage.find('\n', pos);
        std::string line = usage.substr(pos, end - pos);
        pos = end == std::string::npos ? usage.size() : end + 1;
        if (line.rfind("  " + cmd + " ", 0) == 0 || line == "  " + cmd)
            in = true;
        else if (line.rfind("       ", 0) != 0)
            in = false;
        if (in)
            out += (out.empty() || line.rfind("  " + cmd, 0) == 0 ? "usage: noc " + line.substr(2)
                                                                  : line) +
                   "\n";
    }
    return out;
}

} // namespace

int run(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
        !std::strcmp(argv[1], "help")) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    if (!std::strcmp(argv[1], "--version")) {
        std::printf("noc %s\n", kVersion);
        return 0;
    }
    std::string cmd = argv[1];
    for (int i = 2; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
            const std::string usage = command_usage(cmd);
            if (usage.empty()) break; // an unknown command: its error below
            std::fputs(usage.c_str(), stdout);
            std::fputs(
                "\n--chars takes UTF-8 text and ranges such as A-Z; --device takes an index or "
                "a name\nsubstring (default: $NOC_DEVICE, else the first GPU, else the first "
                "CPU device).\n",
                stdout);
            return 0;
        }
    install_temporary_cleanup(); // an interrupted command leaves no temporary behind
    try {
        if (cmd == "devices") return cmd_devices(argc, argv);
        if (cmd == "sdf") return cmd_sdf(argc, argv);
        if (cmd == "bake") return cmd_bake(argc, argv);
        if (cmd == "info") return cmd_info(argc, argv);
        if (cmd == "infer") return cmd_infer(argc, argv);
        if (cmd == "eval") return cmd_eval(argc, argv);
        if (cmd == "render") return cmd_render(argc, argv);
        if (cmd == "scene") return cmd_scene(argc, argv);
        if (cmd == "edit") return cmd_edit(argc, argv);
        if (cmd == "refine") return cmd_refine(argc, argv);
        if (cmd == "atlas") return cmd_atlas(argc, argv);
        std::fprintf(stderr, "noc: unknown command '%s'\n\n%s", cmd.c_str(), kUsage);
        return 2;
    } catch (const noc::Error& e) {
        std::fprintf(stderr, "noc %s: error (%s): %s\n", cmd.c_str(),
                     noc::error_kind_name(e.kind()), e.what());
        return e.kind() == noc::ErrorKind::InvalidArgument ? 2 : 1;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "noc %s: error: out of memory\n", cmd.c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "noc %s: error: %s\n", cmd.c_str(), e.what());
        return 1;
    }
}

} // namespace noc::cli

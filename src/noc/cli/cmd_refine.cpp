// noc refine: the image phase on a baked pack (docs/design.md, "Image-space training").
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/cli/progress.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"

#include <cstdio>
#include <functional>

namespace noc::cli {

int cmd_refine(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"-o", "--out", "--font", "--device", "--group", "--iterations", "--weight", "--lr",
               "--pixels", "--size", "--random-sizes", "--target", "--edge-weight",
               "--edge-texels"},
              {});
    if (args.positional().size() != 1) Args::fail("noc refine: give exactly one PACK");
    const std::string pack_path = args.positional()[0];
    const std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (out.empty()) Args::fail("noc refine: -o OUT.nocpack is required");
    RefineOptions options;
    ImagePhaseSettings& im = options.image;
    im.iterations = static_cast<int>(args.get_int("--iterations", 1000, 1, 1000000));
    im.weight = args.get_double("--weight", im.weight, 0, 1e6);
    im.lr = args.get_double("--lr", im.lr, 1e-9, 1);
    im.frac_pixels = args.get_double("--pixels", im.frac_pixels, 0.01, 0.99);
    im.display_size = static_cast<int>(args.get_int("--size", im.display_size, 16, 4096));
    im.random_sizes = static_cast<int>(args.get_int("--random-sizes", im.random_sizes, 0, 16));
    const std::string target = args.get("--target", "coverage");
    if (target != "coverage" && target != "sdf")
        Args::fail("noc refine: --target is coverage or sdf");
    im.target = target == "sdf" ? ImageTarget::ExactSdf : ImageTarget::Coverage;
    im.edge_weight = args.get_double("--edge-weight", im.edge_weight, 0, 1e6);
    im.edge_texels = args.get_double("--edge-texels", im.edge_texels, 0, 64);
    options.group = static_cast<int>(args.get_int("--group", 0, 0, 1000000));

    // The output is reserved, the pack read and its font verified before any work.
    const std::string font_option = args.get("--font");
    std::vector<std::string> inputs = {pack_path};
    if (!font_option.empty()) inputs.push_back(font_option);
    PendingOutput pack_file(out, inputs);
    const NocPack pack = read_nocpack(pack_path);
    const FontFace font =
        open_pack_font_face(pack, pack_path, find_pack_font(pack, pack_path, font_option));
    Runtime rt(args.get("--device"));
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());
    std::printf("refining %zu glyphs of %s: %s\n", pack.glyphs.size(), pack.font_name.c_str(),
                image_phase_note(im).c_str());
    std::fflush(stdout);
    ProgressReporter reporter(pack.font_name);
    NocPack refined = refine_pack(rt, pack, font, options, std::ref(reporter));
    reporter.finish();
    write_nocpack(pack_file, refined);
    std::printf("wrote %s: %zu glyphs refined\n", out.c_str(), refined.glyphs.size());
    return 0;
}

} // namespace noc::cli

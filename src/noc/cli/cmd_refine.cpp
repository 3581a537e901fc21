// noc refine: the image phase on a baked pack (docs/design.md, "Image-space training").
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/cli/progress.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <cstdio>
#include <functional>
#include <memory>

namespace noc::cli {

namespace {

struct RefineArgs {
    std::string pack, out, font, device, target = "coverage";
    RefineOptions options;
    RefineArgs() { options.image.iterations = 1000; }
};

int run_refine(RefineArgs a) {
    ImagePhaseSettings& im = a.options.image;
    im.target = a.target == "sdf" ? ImageTarget::ExactSdf : ImageTarget::Coverage;
    // The output is reserved, the pack read and its font verified before any work.
    std::vector<std::string> inputs = {a.pack};
    if (!a.font.empty()) inputs.push_back(a.font);
    check_output_set({{"-o", a.out}}, {{"PACK", a.pack}, {"--font", a.font}});
    PendingOutput pack_file(a.out, inputs);
    const NocPack pack = read_nocpack(a.pack);
    const FontFace font = open_pack_font_face(pack, a.pack, find_pack_font(pack, a.pack, a.font));
    ProfiledRuntime rt(a.device);
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());
    std::printf("refining %zu glyphs of %s: %s\n", pack.glyphs.size(), pack.font_name.c_str(),
                image_phase_note(im).c_str());
    std::fflush(stdout);
    ProgressReporter reporter(pack.font_name);
    NocPack refined = refine_pack(rt, pack, font, a.options, std::ref(reporter));
    reporter.finish();
    write_nocpack(pack_file, refined);
    std::printf("wrote %s: %zu glyphs refined\n", a.out.c_str(), refined.glyphs.size());
    return 0;
}

} // namespace

Command refine_command() {
    return {"refine", "the image phase on a baked pack: crisp renders at display sizes",
            "Each glyph's model starts from the pack and is fitted to its outline's exact\n"
            "coverage in frames of --size pixels (and --random-sizes more), beside its bake's SDF\n"
            "samples; masks and metrics stay. The font is --font, else the pack's own, else one\n"
            "beside it, checked against the pack's SHA-256.\n",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<RefineArgs>();
                ImagePhaseSettings& im = a->options.image;
                app.add_option("PACK", a->pack, "the baked pack")->required();
                add_out(app, a->out, "OUT.nocpack", "the refined pack to write");
                add_int(app, "--iterations", im.iterations, 1, 1000000, "the phase's steps");
                add_number(app, "--weight", im.weight, 0, 1e6, "the image loss's weight");
                add_number(app, "--edge-weight", im.edge_weight, 0, 1e6,
                           "the weight of the texel centres at the outline, relative");
                add_number(app, "--edge-texels", im.edge_texels, 0, 64,
                           "texels from the outline the weighted centres reach");
                add_number(app, "--lr", im.lr, 1e-9, 1,
                           "Adam's learning rate (decayed 10x over the phase)");
                add_number(app, "--pixels", im.frac_pixels, 0.01, 0.99,
                           "the share of each batch the pixels take");
                add_int(app, "--size", im.display_size, 16, 4096, "the display frame's side, px");
                add_int(app, "--random-sizes", im.random_sizes, 0, 16,
                        "more frames per glyph at sizes in [size/2, 2 size]");
                add_choice(app, "--target", a->target, {"coverage", "sdf"},
                           "the pixels' target: exact area coverage, or the exact SDF "
                           "alpha-tested");
                add_int(app, "--group", a->options.group, 0, 1000000,
                        "glyphs refined per launch set (0: all at once)");
                add_text(app, "--font", a->font, "the pack's font", "FILE");
                add_device(app, a->device);
                add_profile(app);
                return [a] { return run_refine(*a); };
            }};
}

} // namespace noc::cli

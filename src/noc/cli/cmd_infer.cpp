// noc infer: a pack's textures, inferred by batch-fused inference, as PNG and EXR files.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/font/font_face.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pipeline/infer.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace noc::cli {

namespace {

struct InferArgs {
    std::string pack, out, device;
    int size = 0;
    CLI::Option* size_option = nullptr;
};

int run_infer(const InferArgs& a) {
    const int size = given(a.size_option) ? a.size : 0; // 0: the pack's size
    // DIR/<the pack file's stem>: named by the command line, never by what the pack says.
    const std::string& pack_path = a.pack;
    std::filesystem::path dir =
        std::filesystem::path(a.out) / std::filesystem::path(pack_path).stem();
    NocPack p = read_nocpack(pack_path);
    check_infer_size(p, size); // before the folder and the device
    check_output_folder(dir.string());
    ProfiledRuntime rt(a.device);
    InferredTextures tex = infer(rt, p, size);
    const int S = tex.size;
    for (std::size_t g = 0; g < p.glyphs.size(); ++g) {
        // By character; a glyph without one (a ligature, a glyph baked by index) by its index.
        const PackGlyph& pg = p.glyphs[g];
        const std::string name = pg.codepoint == kNoCodepoint
                                     ? "glyph-" + std::to_string(pg.glyph_index)
                                     : codepoint_label(pg.codepoint);
        std::string base = (dir / name).string();
        write_png(base + ".png", tex.texture(g), S, S, 1, PngDepth::Bits16);
        write_exr(base + ".exr", tex.texture(g), S, S, 1);
    }
    std::printf("device: %s\n%zu textures (%dx%d) -> %s\n", rt.info().name.c_str(), p.glyphs.size(),
                S, S, dir.string().c_str());
    return 0;
}

} // namespace

Command infer_command() {
    return {"infer", "every glyph's texture inferred from a pack (PNG 16-bit and EXR)",
            "Writes DIR/<pack file's stem>/U+XXXX.png and .exr (a glyph without a code point as\n"
            "glyph-<index>); a size whose textures would pass 2 GiB is refused before any work.\n",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<InferArgs>();
                app.add_option("PACK", a->pack, "the pack file")->required();
                add_out(app, a->out, "DIR", "the folder to write into (made if missing)");
                a->size_option = add_int(app, "--size", a->size, kMinInferSize, kMaxInferSize,
                                         "texture size, any N (default: the pack's)");
                a->size_option->default_str("");
                add_device(app, a->device);
                add_profile(app);
                return [a] { return run_infer(*a); };
            }};
}

} // namespace noc::cli

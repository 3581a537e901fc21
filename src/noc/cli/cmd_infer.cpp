// noc infer: a pack's textures, inferred by batch-fused inference, as PNG and EXR files.
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/font/font_face.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pipeline/infer.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <cstdio>
#include <filesystem>

namespace noc::cli {

int cmd_infer(int argc, char** argv) {
    Args args(argc, argv, 2, {"--out", "--device", "--size"}, {});
    if (args.positional().size() != 1) Args::fail("noc infer: give one FILE.nocpack");
    if (!args.has("--out")) Args::fail("noc infer: --out DIR is required");
    int size = static_cast<int>(args.get_int("--size", 0, kMinInferSize, kMaxInferSize));
    // DIR/<the pack file's stem>: named by the command line, never by what the pack says.
    const std::string& pack_path = args.positional()[0];
    std::filesystem::path dir =
        std::filesystem::path(args.get("--out")) / std::filesystem::path(pack_path).stem();
    NocPack p = read_nocpack(pack_path);
    check_infer_size(p, size); // before the folder and the device
    check_output_folder(dir.string());
    Runtime rt(args.get("--device"));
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

} // namespace noc::cli

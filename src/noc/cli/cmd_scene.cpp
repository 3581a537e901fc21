// noc scene: a benchmark scene of many random glyph instances (render/scene.hpp) through the
// real-time renderer into an RGBA8 PNG.
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/cli/pack_files.hpp"
#include "noc/cli/scene_options.hpp"
#include "noc/image/image_io.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/render/rasterizer.hpp"

#include <cstdio>

namespace noc::cli {

int cmd_scene(int argc, char** argv) {
    std::set<std::string> options = scene_value_options();
    options.insert({"--packs", "-o", "--out", "--device", "--backend", "--frames"});
    Args args(argc, argv, 2, options, {kNoRotation}, {"--packs"});
    std::vector<std::string> paths = args.all("--packs");
    for (const std::string& p : args.positional())
        paths.push_back(p);
    if (paths.empty()) Args::fail("noc scene: --packs PACK... is required");
    std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (!out.empty()) require_image_extension(out, ".png"); // a PNG frame, named so
    if (out.empty()) Args::fail("noc scene: -o FILE.png is required");
    const SceneSettings s = scene_settings(args);
    int frames = static_cast<int>(args.get_int("--frames", 1, 1, 100000));
    PendingOutput image_file(out, paths);
    std::vector<NocPack> packs = read_packs(paths);
    std::vector<const NocPack*> ptrs;
    for (const NocPack& p : packs)
        ptrs.push_back(&p);
    std::vector<PackGlyphRef> glyphs = all_pack_glyphs(ptrs);
    Scene sc = scene_from_options(args, static_cast<std::uint32_t>(glyphs.size()));

    Runtime rt(args.get("--device"));
    PoolBackend pb = parse_pool_backend(args.get("--backend"), rt.info());
    // Every glyph is in the scene; a frame samples at most NOC_FRAME_PAGES pool pages.
    const std::uint64_t most =
        std::uint64_t(TexturePool(rt, 64, pb).slots_per_page()) * kFramePages;
    if (glyphs.size() > most)
        Args::fail("noc scene: " + std::to_string(glyphs.size()) +
                   " glyphs are more than a frame samples (" + std::to_string(most) + ", " +
                   std::to_string(kFramePages) + " texture pool pages)");
    PackTextures textures(rt, ptrs, glyphs, 0, pb);
    Rasterizer raster(rt, pb,
                      pb == PoolBackend::Image ? FrameBackend::Image : FrameBackend::Buffer);
    raster.set_scene(sc, textures.slots());
    RasterTimings t;
    for (int f = 0; f < frames; ++f)
        t = raster.render(textures.pool(), 0.5f, static_cast<float>(packs[0].spread));
    write_png(image_file, Rgba8Image{sc.width, sc.height, raster.read_frame()});
    std::printf("device: %s\n%u instances of %zu glyphs on %zu pool pages, %dx%d -> %s\nwarm-up "
                "(BFI) %.1f ms; last "
                "frame %.1f ms (binning %.1f ms, shading %.1f ms)\n",
                rt.info().name.c_str(), s.instances, glyphs.size(), textures.pool().pages(),
                sc.width, sc.height, out.c_str(), textures.seconds() * 1e3, t.total_s * 1e3,
                t.bin_s * 1e3, t.shade_s * 1e3);
    return 0;
}

} // namespace noc::cli

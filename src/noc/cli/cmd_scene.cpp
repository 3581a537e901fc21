// noc scene: a benchmark scene of many random glyph instances (render/scene.hpp) through the
// real-time renderer into an RGBA8 PNG.
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/cli/pack_files.hpp"
#include "noc/image/image_io.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/render/rasterizer.hpp"

#include <cstdio>

namespace noc::cli {

int cmd_scene(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"--packs", "--instances", "--seed", "--min-size", "--max-size", "--width",
               "--height", "-o", "--out", "--device", "--backend", "--frames"},
              {"--no-rotation"}, {"--packs"});
    std::vector<std::string> paths = args.all("--packs");
    for (const std::string& p : args.positional())
        paths.push_back(p);
    if (paths.empty()) Args::fail("noc scene: --packs PACK... is required");
    std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (out.empty()) Args::fail("noc scene: -o FILE.png is required");
    SceneSettings s;
    s.instances = static_cast<std::uint32_t>(args.get_int("--instances", 5000, 0, 1 << 24));
    s.seed = static_cast<std::uint64_t>(args.get_int("--seed", 1, 0, 0x7FFFFFFF));
    s.min_size = static_cast<float>(args.get_int("--min-size", 8, 1, 4096));
    s.max_size = static_cast<float>(args.get_int("--max-size", 64, 1, 4096));
    s.width = static_cast<int>(args.get_int("--width", 1920, 1, 16384));
    s.height = static_cast<int>(args.get_int("--height", 1080, 1, 16384));
    s.rotate = !args.flag("--no-rotation");
    int frames = static_cast<int>(args.get_int("--frames", 1, 1, 100000));
    PendingOutput image_file(out, paths);
    std::vector<NocPack> packs = read_packs(paths);
    std::vector<const NocPack*> ptrs;
    for (const NocPack& p : packs)
        ptrs.push_back(&p);
    std::vector<PackGlyphRef> glyphs = all_pack_glyphs(ptrs);
    Scene sc = generate_scene(s, static_cast<std::uint32_t>(glyphs.size()));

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

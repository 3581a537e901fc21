// noc scene: a benchmark scene of many random glyph instances (render/scene.hpp) through the
// real-time renderer into an RGBA8 PNG.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/cli/pack_files.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/cli/scene_options.hpp"
#include "noc/image/image_io.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/render/rasterizer.hpp"

#include <cstdio>
#include <memory>

namespace noc::cli {

namespace {

struct SceneArgs {
    std::vector<std::string> packs, packs_after;
    std::string out, device, backend;
    int frames = 1;
    SceneOptions scene;
};

int run_scene(const SceneArgs& a) {
    std::vector<std::string> paths = a.packs;
    paths.insert(paths.end(), a.packs_after.begin(), a.packs_after.end());
    if (paths.empty()) fail("--packs PACK... is required");
    const std::string& out = a.out;
    require_frame_extension(out); // a PNG frame (or another format with OpenImageIO)
    const SceneSettings s = scene_settings(a.scene);
    const int frames = a.frames;
    std::vector<StyleGraph> styles = read_style_options(a.scene.effects);
    std::vector<NamedFile> input_files = style_inputs(a.scene.effects, styles);
    for (const std::string& p : paths)
        input_files.push_back({"--packs", p});
    check_output_set({{"-o", out}}, input_files);
    std::vector<std::string> inputs;
    for (const NamedFile& f : input_files)
        inputs.push_back(f.path);
    PendingOutput image_file(out, inputs);
    // The work, said before it starts: a large scene takes minutes before its first output.
    std::printf("scene: %u instances, %d frame%s of %dx%d -> %s\n", s.instances, frames,
                frames == 1 ? "" : "s", s.width, s.height, out.c_str());
    std::fflush(stdout);
    std::vector<NocPack> packs = read_packs(paths);
    std::vector<const NocPack*> ptrs;
    for (const NocPack& p : packs)
        ptrs.push_back(&p);
    std::vector<PackGlyphRef> glyphs = all_pack_glyphs(ptrs);
    Scene sc =
        scene_from_options(a.scene, static_cast<std::uint32_t>(glyphs.size()), std::move(styles));
    sc.margin = static_cast<float>(packs[0].margin);
    // Style lengths in em: each instance's glyph knows its texels per em.
    for (GlyphInstance& g : sc.instances) {
        const double em = glyph_em_texels(packs[glyphs[g.texture].pack], glyphs[g.texture].glyph);
        if (em > 0) g.em_texels = static_cast<float>(em);
    }

    ProfiledRuntime rt(a.device);
    PoolBackend pb = parse_pool_backend(a.backend, rt.info());
    // Every glyph is in the scene; a frame samples at most NOC_FRAME_PAGES pool pages.
    const std::uint64_t most =
        std::uint64_t(TexturePool(rt, 64, pb).slots_per_page()) * kFramePages;
    if (glyphs.size() > most)
        fail(std::to_string(glyphs.size()) + " glyphs are more than a frame samples (" +
             std::to_string(most) + ", " + std::to_string(kFramePages) + " texture pool pages)");
    PackTextures textures(rt, ptrs, glyphs, 0, pb);
    Rasterizer raster(rt, pb,
                      pb == PoolBackend::Image ? FrameBackend::Image : FrameBackend::Buffer);
    raster.set_scene(sc, textures.slots());
    RasterTimings t;
    for (int f = 0; f < frames; ++f)
        t = raster.render(textures.pool(), 0.5f, static_cast<float>(packs[0].spread));
    write_image(image_file, Rgba8Image{sc.width, sc.height, raster.read_frame()});
    std::printf("device: %s\n%u instances of %zu glyphs on %zu pool pages, %dx%d -> %s\nwarm-up "
                "(BFI) %.1f ms; last "
                "frame %.1f ms (binning %.1f ms, shading %.1f ms)\n",
                rt.info().name.c_str(), s.instances, glyphs.size(), textures.pool().pages(),
                sc.width, sc.height, out.c_str(), textures.seconds() * 1e3, t.total_s * 1e3,
                t.bin_s * 1e3, t.shade_s * 1e3);
    return 0;
}

} // namespace

Command scene_command() {
    return {"scene",
            "a benchmark scene of N random glyph instances through the real-time "
            "renderer",
            "", [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<SceneArgs>();
                app.add_option("PACK", a->packs_after, "more packs (as --packs)");
                // Not CLI11-required: the packs may come as positionals instead.
                app.add_option("--packs", a->packs, "the packs whose glyphs the scene draws")
                    ->type_name("PACK");
                add_out(app, a->out, "OUT.png", "the last frame (RGBA PNG)");
                add_scene_options(app, a->scene, true);
                add_int(app, "--frames", a->frames, 1, 100000, "frames drawn (the last is timed)");
                add_backend(app, a->backend);
                add_device(app, a->device);
                add_profile(app);
                return [a] { return run_scene(*a); };
            }};
}

} // namespace noc::cli

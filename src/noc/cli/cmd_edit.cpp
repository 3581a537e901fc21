// noc edit: fine-tune one glyph of a pack so that its render matches a target image (edit
// feedback, docs/design.md "Edit feedback").
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/cli/scene_options.hpp"
#include "noc/feedback/glyph_edit.hpp"
#include "noc/feedback/scene_edit.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/font_face.hpp"
#include "noc/image/image_io.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace noc::cli {

namespace {

// A scene edit's default learning rate: a frame's glyphs are small (a few pixels per texel at
// most), so smaller steps than a glyph edit at 512 px.
constexpr double kSceneLr = 2e-3;

// The target: grayscale (or grayscale + alpha), 8- or 16-bit, 1 = ink, exactly size × size.
std::vector<float> read_target(const std::string& path, int size) {
    ImageData img = read_image(path);
    if (img.channels != 1 && img.channels != 2)
        throw Error(ErrorKind::Image, path + ": the target has " + std::to_string(img.channels) +
                                          " channels; give a grayscale image (1 = ink)");
    if (img.width != size || img.height != size)
        throw Error(ErrorKind::Image, path + ": the target is " + std::to_string(img.width) + "x" +
                                          std::to_string(img.height) + ", the glyph's frame " +
                                          std::to_string(size) + "x" + std::to_string(size));
    std::vector<float> out(std::size_t(size) * size);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = img.pixels[i * img.channels];
    return out;
}

// The scene's target frame: RGB or RGBA, 8- or 16-bit, exactly the scene's size; packed RGBA8
// (alpha 1 for RGB) as the rasterizer's frames.
std::vector<std::uint32_t> read_target_frame(const std::string& path, int width, int height) {
    ImageData img = read_image(path);
    if (img.channels != 3 && img.channels != 4)
        throw Error(ErrorKind::Image, path + ": the target frame has " +
                                          std::to_string(img.channels) +
                                          " channels; give an RGB or RGBA frame");
    if (img.width != width || img.height != height)
        throw Error(ErrorKind::Image, path + ": the target frame is " + std::to_string(img.width) +
                                          "x" + std::to_string(img.height) + ", the scene " +
                                          std::to_string(width) + "x" + std::to_string(height));
    std::vector<std::uint32_t> out(std::size_t(width) * height);
    for (std::size_t p = 0; p < out.size(); ++p)
        for (int ch = 0; ch < 4; ++ch) {
            float v = ch < img.channels ? img.pixels[p * img.channels + ch] : 1.0f;
            out[p] |= static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f))
                      << (8 * ch);
        }
    return out;
}

void print_progress(const EditProgress& p) {
    std::printf("  iteration %d/%d: loss %.4g (image %.4g, rec %.4g), %.1f s\n", p.iteration,
                p.iterations, p.loss, p.image_loss, p.rec_loss, p.elapsed_s);
    std::fflush(stdout);
}

// The scene form: a target frame of `noc scene`'s scene with the same options.
int edit_scene_command(const Args& args, const std::string& pack_path, const std::string& out,
                       const std::string& target_path, const EditSettings& s,
                       PendingOutput& output) {
    NocPack pack = read_nocpack(pack_path);
    const Scene scene = scene_from_options(args, static_cast<std::uint32_t>(pack.glyphs.size()));
    std::vector<std::uint32_t> target = read_target_frame(target_path, scene.width, scene.height);
    Runtime rt(args.get("--device"));
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());
    std::printf("editing the glyphs of %s through a scene of %zu instances, %dx%d (%s mode): %d "
                "iterations\n",
                pack_path.c_str(), scene.instances.size(), scene.width, scene.height,
                s.mode == EditMode::Cache ? "cache" : "texture", s.iterations);
    std::fflush(stdout);
    SceneEditResult r = edit_scene(rt, pack, scene, target, s, print_progress);
    if (s.mode == EditMode::Cache)
        write_nocpack(output, pack);
    else
        write_png(output, Rgba8Image{scene.width, scene.height, r.frame});
    std::printf("%u glyphs edited; loss %.4g -> %.4g\n", r.glyphs, r.first_loss, r.last_loss);
    std::printf("PSNR of the frame against the target: %.2f dB before, %.2f dB after; %.1f s "
                "(%.1f ms a feedback step, %.1f ms of it the rasterizer's backward pass)\n",
                r.psnr_before, r.psnr_after, r.seconds, 1e3 * r.seconds_per_step,
                1e3 * r.backward_seconds_per_step);
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

} // namespace

int cmd_edit(int argc, char** argv) {
    std::set<std::string> options = scene_value_options();
    options.insert({"--char", "--glyph", "--target", "-o", "--out", "--mode", "--device",
                    "--iterations", "--image-weight", "--rec-weight", "--anchor-weight", "--lr",
                    "--grid"});
    Args args(argc, argv, 2, options, {"--scene", kNoRotation});
    if (args.positional().size() != 1) Args::fail("noc edit: give exactly one PACK file");
    const std::string pack_path = args.positional()[0];
    const std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (out.empty()) Args::fail("noc edit: -o OUT is required");
    if (!args.has("--target")) Args::fail("noc edit: --target TARGET.png is required");
    const bool scene = args.flag("--scene");
    if (scene && (args.has("--char") || args.has("--glyph")))
        Args::fail("noc edit: --scene edits every glyph the scene draws; leave out --char/--glyph");
    if (!scene) {
        for (const std::string& o : scene_value_options())
            if (args.has(o)) Args::fail("noc edit: " + o + " describes a scene: add --scene");
        if (args.flag(kNoRotation))
            Args::fail("noc edit: --no-rotation describes a scene: add --scene");
    }
    if (scene && args.has("--grid"))
        Args::fail("noc edit: --grid is the glyph form's; a scene samples the pack's textures");
    // The glyph: by character, or by glyph index (a ligature baked with --closure has no
    // character).
    if (!scene && args.has("--char") == args.has("--glyph"))
        Args::fail("noc edit: give --char C or --glyph INDEX (one of them)");
    std::vector<char32_t> chars;
    long glyph_index = -1;
    if (args.has("--char")) {
        chars = parse_char_set(args.get("--char"));
        if (chars.size() != 1) Args::fail("noc edit: --char takes exactly one character");
    } else if (args.has("--glyph")) {
        glyph_index = args.get_int("--glyph", 0, 0, 0xFFFFFFFFL);
    }
    EditSettings s;
    s.iterations = static_cast<int>(args.get_int("--iterations", s.iterations, 1, 1000000));
    s.image_weight = args.get_double("--image-weight", s.image_weight, 0, 1e6);
    s.rec_weight = args.get_double("--rec-weight", s.rec_weight, 0, 1e6);
    s.anchor_weight = args.get_double("--anchor-weight", s.anchor_weight, 0, 1e6);
    s.lr = args.get_double("--lr", scene ? kSceneLr : 0, 0, 10);
    s.grid = static_cast<int>(args.get_int("--grid", s.grid, 8, 2048));
    if (s.image_weight == 0 && s.rec_weight == 0)
        Args::fail("noc edit: --image-weight and --rec-weight are both 0: nothing to minimise");
    const std::string mode = args.get("--mode", "cache");
    if (mode != "cache" && mode != "texture")
        Args::fail("noc edit: --mode is cache (the model, persistent) or texture (the texels)");
    s.mode = parse_edit_mode(mode);
    s.validate();
    const std::string target_path = args.get("--target");
    auto ends_with = [&](const std::string& suffix) {
        return out.size() >= suffix.size() &&
               out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (s.mode == EditMode::Texture && !ends_with(".png"))
        Args::fail("noc edit: --mode texture writes the edited render: -o OUT.png");
    if (s.mode == EditMode::Cache && ends_with(".png"))
        Args::fail("noc edit: cache mode writes a pack: -o OUT.nocpack (texture mode writes PNGs)");
    // Cache mode writes a pack; texture mode (not persistent) the edited render.
    PendingOutput output(out, {pack_path, target_path});
    if (scene) return edit_scene_command(args, pack_path, out, target_path, s, output);

    NocPack pack = read_nocpack(pack_path);
    std::uint32_t glyph = 0;
    auto wanted = [&](const PackGlyph& g) {
        return chars.empty() ? g.glyph_index == glyph_index : g.codepoint == chars[0];
    };
    while (glyph < pack.glyphs.size() && !wanted(pack.glyphs[glyph]))
        ++glyph;
    const std::string what =
        chars.empty() ? "glyph " + std::to_string(glyph_index) : codepoint_label(chars[0]);
    if (glyph == pack.glyphs.size())
        throw Error(ErrorKind::MissingGlyph, pack_path + ": the pack has no " + what);
    std::vector<float> target = read_target(target_path, s.render_size);

    Runtime rt(args.get("--device"));
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());
    std::printf("editing %s of %s (%s mode): %d iterations at %dx%d\n", what.c_str(),
                pack_path.c_str(), s.mode == EditMode::Cache ? "cache" : "texture", s.iterations,
                s.grid, s.grid);
    std::fflush(stdout);
    EditResult r = edit_glyph(rt, pack, glyph, target, s, print_progress);
    if (s.mode == EditMode::Cache) {
        write_nocpack(output, pack);
    } else {
        std::vector<float> render = render_edited_texture(rt, pack, r.texture, s);
        write_png(output, render.data(), s.render_size, s.render_size, 1);
    }
    std::printf("PSNR against the target: %.2f dB before, %.2f dB after; %.1f s (%.1f ms a step)\n",
                r.psnr_before, r.psnr_after, r.seconds, 1e3 * r.seconds_per_step);
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

} // namespace noc::cli

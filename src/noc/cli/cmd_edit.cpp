// noc edit: fine-tune one glyph of a pack so that its render matches a target image (edit
// feedback, docs/design.md "Edit feedback").
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/cli/scene_options.hpp"
#include "noc/eval/json_writer.hpp"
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
#include <memory>

namespace noc::cli {

namespace {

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

// --report: what the edit printed, at full precision (JSON numbers of 10 significant digits),
// for scripts that compare PSNRs.
std::string edit_report(const char* form, const EditSettings& s, std::uint32_t glyphs,
                        double psnr_before, double psnr_after, double first_loss, double last_loss,
                        double seconds, double seconds_per_step) {
    JsonWriter j;
    j.begin_object().key("form").value(form);
    j.key("mode").value(s.mode == EditMode::Cache ? "cache" : "texture");
    j.key("iterations").value(static_cast<long long>(s.iterations));
    j.key("glyphs").value(static_cast<long long>(glyphs));
    j.key("psnr_before").value(psnr_before).key("psnr_after").value(psnr_after);
    j.key("first_loss").value(first_loss).key("last_loss").value(last_loss);
    j.key("seconds").value(seconds).key("seconds_per_step").value(seconds_per_step);
    j.end_object();
    return j.str() + "\n";
}

void print_progress(const EditProgress& p) {
    std::printf("  iteration %d/%d: loss %.4g (image %.4g, rec %.4g), %.1f s\n", p.iteration,
                p.iterations, p.loss, p.image_loss, p.rec_loss, p.elapsed_s);
    std::fflush(stdout);
}

struct EditArgs {
    std::string pack, out, target, chars, mode = "cache", device, report;
    long glyph = 0;
    bool scene = false;
    EditSettings settings;
    SceneOptions scene_options;
    CLI::Option *char_option = nullptr, *glyph_option = nullptr, *grid_option = nullptr;
};

// The scene form: a target frame of `noc scene`'s scene with the same options.
int edit_scene_command(const EditArgs& args, const std::string& pack_path, const std::string& out,
                       const std::string& target_path, const EditSettings& s, PendingOutput& output,
                       PendingOutput* report) {
    NocPack pack = read_nocpack(pack_path);
    const Scene scene =
        scene_from_options(args.scene_options, static_cast<std::uint32_t>(pack.glyphs.size()));
    std::vector<std::uint32_t> target = read_target_frame(target_path, scene.width, scene.height);
    ProfiledRuntime rt(args.device);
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
    if (report) {
        const std::string text =
            edit_report("scene", s, r.glyphs, r.psnr_before, r.psnr_after, r.first_loss,
                        r.last_loss, r.seconds, r.seconds_per_step);
        report->commit(text.data(), text.size());
    }
    std::printf("%u glyphs edited; loss %.4g -> %.4g\n", r.glyphs, r.first_loss, r.last_loss);
    std::printf("PSNR of the frame against the target: %.2f dB before, %.2f dB after; %.1f s "
                "(%.1f ms a feedback step, %.1f ms of it the rasterizer's backward pass)\n",
                r.psnr_before, r.psnr_after, r.seconds, 1e3 * r.seconds_per_step,
                1e3 * r.backward_seconds_per_step);
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

int run_edit(const EditArgs& args) {
    const std::string& pack_path = args.pack;
    const std::string& out = args.out;
    const bool scene = args.scene;
    const bool by_char = given(args.char_option), by_glyph = given(args.glyph_option);
    if (scene && (by_char || by_glyph))
        fail("--scene edits every glyph the scene draws; leave out --char/--glyph");
    if (!scene)
        if (const CLI::Option* o = first_scene_option(args.scene_options))
            fail(o->get_name() + " describes a scene: add --scene");
    if (scene && given(args.grid_option))
        fail("--grid is the glyph form's; a scene samples the pack's textures");
    // The glyph: by character, or by glyph index (a ligature baked with --closure has no
    // character).
    if (!scene && by_char == by_glyph) fail("give --char C or --glyph INDEX (one of them)");
    std::vector<char32_t> chars;
    const long glyph_index = by_glyph ? args.glyph : -1;
    if (by_char) {
        chars = parse_char_set(args.chars);
        if (chars.size() != 1) fail("--char takes exactly one character, not '" + args.chars + "'");
    }
    EditSettings s = args.settings;
    if (s.image_weight == 0 && s.rec_weight == 0)
        fail("--image-weight and --rec-weight are both 0: nothing to minimise");
    s.mode = parse_edit_mode(args.mode);
    s.validate();
    const std::string& target_path = args.target;
    auto ends_with = [&](const std::string& suffix) {
        return out.size() >= suffix.size() &&
               out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (s.mode == EditMode::Texture && !ends_with(".png"))
        fail("--mode texture writes the edited render: -o OUT.png");
    if (s.mode == EditMode::Cache && ends_with(".png"))
        fail("cache mode writes a pack: -o OUT.nocpack (texture mode writes PNGs)");
    // Cache mode writes a pack; texture mode (not persistent) the edited render.
    check_output_set({{"-o", out}, {"--report", args.report}},
                     {{"PACK", pack_path}, {"--target", target_path}});
    PendingOutput output(out, {pack_path, target_path});
    std::unique_ptr<PendingOutput> report;
    if (!args.report.empty())
        report = std::make_unique<PendingOutput>(args.report,
                                                 std::vector<std::string>{pack_path, target_path});
    if (scene)
        return edit_scene_command(args, pack_path, out, target_path, s, output, report.get());

    NocPack pack = read_nocpack(pack_path);
    const std::uint32_t glyph =
        find_edit_glyph(pack, chars.empty() ? 0 : chars[0], glyph_index, pack_path);
    const std::string what =
        chars.empty() ? "glyph " + std::to_string(glyph_index) : codepoint_label(chars[0]);
    std::vector<float> target = read_target(target_path, s.render_size);

    ProfiledRuntime rt(args.device);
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
    if (report) {
        const std::string text =
            edit_report("glyph", s, 1, r.psnr_before, r.psnr_after, r.first_loss, r.last_loss,
                        r.seconds, r.seconds_per_step);
        report->commit(text.data(), text.size());
    }
    std::printf("PSNR against the target: %.2f dB before, %.2f dB after; %.1f s (%.1f ms a step)\n",
                r.psnr_before, r.psnr_after, r.seconds, 1e3 * r.seconds_per_step);
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

} // namespace

Command edit_command() {
    return {"edit", "fine-tune glyphs so that their render matches a target image",
            "Two forms. The glyph form (--char C or --glyph INDEX): TARGET is a 512x512 grayscale\n"
            "PNG (1 = ink) in the frame noc eval renders that glyph in. The scene form (--scene\n"
            "and noc scene's scene options): TARGET is a frame of that scene (RGB or RGBA, its\n"
            "size). Cache mode writes the pack with the edited models; texture mode (not\n"
            "persistent) writes the edited render or frame as a PNG.\n",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<EditArgs>();
                EditSettings& s = a->settings;
                app.add_option("PACK", a->pack, "the pack to edit (never written)")->required();
                a->char_option = add_text(app, "--char", a->chars,
                                          "the glyph form: the "
                                          "character to edit",
                                          "C");
                a->glyph_option = add_long(app, "--glyph", a->glyph, 0, 0xFFFFFFFFL,
                                           "the glyph form: the glyph index to edit", "INDEX");
                a->glyph_option->default_str("");
                app.add_flag("--scene", a->scene, "the scene form: every glyph the scene draws");
                add_text(app, "--target", a->target, "the target image", "TARGET.png")->required();
                add_out(app, a->out, "OUT",
                        "the edited pack (.nocpack), or in texture mode "
                        "the edited render (.png)");
                add_int(app, "--iterations", s.iterations, 1, 1000000, "feedback steps");
                add_choice(app, "--mode", a->mode, {"cache", "texture"},
                           "edit the models (persistent) or the texels");
                add_number(app, "--image-weight", s.image_weight, 0, 1e6,
                           "the image loss's weight");
                add_number(app, "--rec-weight", s.rec_weight, 0, 1e6,
                           "the reconstruction loss's weight");
                add_number(app, "--anchor-weight", s.anchor_weight, 0, 1e6,
                           "cache mode: the reconstruction loss's weight on the pack's own grid");
                add_number(app, "--lr", s.lr, 0, 10,
                           "Adam's learning rate (default: 0.01; 0.002 with --scene)")
                    ->default_str("");
                a->grid_option = add_int(app, "--grid", s.grid, 8, 2048,
                                         "the glyph form: texels of the grid the edit infers");
                add_scene_options(app, a->scene_options);
                add_text(app, "--report", a->report,
                         "also write the PSNRs and losses, unrounded, as JSON", "FILE.json");
                add_device(app, a->device);
                add_profile(app);
                return [a] { return run_edit(*a); };
            }};
}

} // namespace noc::cli

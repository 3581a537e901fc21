// noc render: text in baked fonts through the real-time renderer (pipeline/text_renderer.hpp)
// into an RGBA8 PNG.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/cli/pack_files.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/cli/style_options.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/text_renderer.hpp"

#include <cstdio>
#include <memory>

namespace noc::cli {

namespace {

struct RenderArgs {
    std::vector<std::string> packs;
    std::string text, out, color = "#FFFFFF", background = "#000000", font, features, device,
                           backend;
    int size = 64, padding = 16, face = 0;
    EffectOptions effects;
};

// "\n" in --text starts a new line (as a newline typed in the argument does) and "\\" is a
// backslash: a shell line cannot always hold a literal newline. Any other backslash stays.
std::string unescape_text(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '\\' && i + 1 < s.size() && (s[i + 1] == 'n' || s[i + 1] == '\\')) {
            out += s[i + 1] == 'n' ? '\n' : '\\';
            ++i;
        } else {
            out += s[i];
        }
    }
    return out;
}

int run_render(const RenderArgs& a) {
    const std::string& out = a.out;
    require_frame_extension(out); // a PNG frame (or another format with OpenImageIO)
    TextStyle style;
    style.size_px = static_cast<float>(a.size);
    parse_color(a.color, style.color, "--color");
    style.features = a.features;
    FrameStyle frame;
    parse_color(a.background, frame.background, "--background");
    frame.padding = static_cast<float>(a.padding);
    parse_effect_options(a.effects, frame.effects);
    std::vector<StyleGraph> styles = read_style_options(a.effects);
    std::vector<NamedFile> input_files = style_inputs(a.effects, styles);
    if (!styles.empty()) frame.style = std::move(styles[0]);
    TextRendererOptions options;
    const std::string text = unescape_text(a.text);

    std::vector<NocPack> packs = read_packs(a.packs);
    const std::string& pack_path = a.packs[0];
    // The font: --font, else the one embedded in the pack, else one beside it; verified by hash.
    const std::string font = find_pack_font(packs[0], pack_path, a.font);
    for (const std::string& p : a.packs)
        input_files.push_back({"PACK", p});
    if (!font.empty()) input_files.push_back({"the font", font});
    check_output_set({{"-o", out}}, input_files);
    std::vector<std::string> inputs;
    for (const NamedFile& f : input_files)
        inputs.push_back(f.path);
    PendingOutput image_file(out, inputs);
    ShapingFont shaping = open_pack_font(packs[0], pack_path, font, a.face);
    ProfiledRuntime rt(a.device);
    options.backend = parse_pool_backend(a.backend, rt.info());
    TextRenderer renderer(rt, std::move(packs), std::move(shaping), options);
    Rgba8Image image = renderer.render(text, style, frame);
    write_image(image_file, image);
    const TextRenderTimings& t = renderer.timings();
    std::printf("device: %s\n%zu glyphs, %dx%d -> %s (inference %.1f ms, frame %.1f ms)\n"
                "baseline origin %.6f,%.6f\n",
                rt.info().name.c_str(), renderer.glyphs().glyphs.size(), image.width, image.height,
                out.c_str(), t.inference_s * 1e3, t.frame.total_s * 1e3, renderer.origin_x(),
                renderer.origin_y());
    return 0;
}

} // namespace

Command render_command() {
    return {"render", "text shaped with HarfBuzz through the real-time renderer, into a PNG",
            "The font: --font, else the pack's embedded font, else one named after it beside the\n"
            "pack; a font whose SHA-256 differs from the pack's record is refused. A newline in\n"
            "--text (typed, or \\n) starts a new line, one line height of the font below.\n",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<RenderArgs>();
                app.add_option("PACK", a->packs, "packs of one font")->required();
                add_text(app, "--text", a->text, "the text, UTF-8", "TEXT")->required();
                add_out(app, a->out, "OUT.png", "the image to write (RGBA PNG)");
                add_int(app, "--size", a->size, 1, 4096, "the em size in pixels", "PX");
                add_text(app, "--color", a->color, "the text's colour: #RRGGBB[AA] or r,g,b[,a]",
                         "COLOR");
                add_text(app, "--background", a->background, "the background's colour", "COLOR");
                add_text(app, "--font", a->font, "the font to shape with", "FILE");
                add_face(app, a->face)
                    ->description(
                        "the face of a font collection (packs of format 1 and 2 only; later packs "
                        "record theirs)");
                add_text(app, "--features", a->features,
                         "HarfBuzz features, comma-separated: -liga,+smcp", "LIST");
                add_int(app, "--padding", a->padding, 0, 4096, "pixels around the text", "PX");
                add_effect_options(app, a->effects);
                add_backend(app, a->backend);
                add_device(app, a->device);
                add_profile(app);
                return [a] { return run_render(*a); };
            }};
}

} // namespace noc::cli

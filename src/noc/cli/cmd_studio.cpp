// noc studio: the procedural editor (docs/studio.md) as a local web page: a server on 127.0.0.1
// over one pack, its font and a style, writing only where -o and --style-out say.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/font_face.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/runtime/bounded_file.hpp"
#include "noc/studio/studio_server.hpp"
#include "noc/studio/studio_session.hpp"
#include "noc/style/style_file.hpp"

#include <cstdio>
#include <memory>

namespace noc::cli {

namespace {

struct StudioArgs {
    std::string input, font, style, out, style_out, device, chars = "A-Za-z0-9";
    int port = 0, face = 0, iterations = 600;
    CLI::Option *chars_option = nullptr, *iterations_option = nullptr;
};

bool is_pack_file(const std::string& path) {
    const std::string ext = ".nocpack";
    return path.size() >= ext.size() &&
           path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

// A font: its --chars baked now, quickly (the page's -o saves the pack, edited or not).
NocPack quick_pack(const StudioArgs& a) {
    const std::vector<char32_t> chars = parse_char_set(a.chars);
    FontFace font(a.input, a.face);
    BakeOptions o;
    o.training.iterations = a.iterations;
    o.training.batch = 4096;
    o.measure_accuracy = false;
    Runtime rt(a.device);
    std::printf("noc studio: baking %zu glyphs of %s (%d iterations; noc bake for a full bake)\n",
                chars.size(), a.input.c_str(), a.iterations);
    std::fflush(stdout);
    return bake(rt, font, chars, o).pack;
}

int run_studio(const StudioArgs& a) {
    studio::StudioConfig c;
    const bool pack_input = is_pack_file(a.input);
    if (!pack_input && !a.font.empty()) fail("--font is for a pack; INPUT is a font already");
    c.pack_path = a.input;
    c.face = a.face;
    c.device = a.device;
    std::vector<NamedFile> inputs = {{pack_input ? "PACK" : "FONT", a.input}};
    if (pack_input && (given(a.chars_option) || given(a.iterations_option)))
        fail("--chars and --iterations are for a font's bake; INPUT is a pack");
    const std::vector<NamedFile> outputs = {{"-o", a.out}, {"--style-out", a.style_out}};
    if (pack_input) {
        c.pack = read_nocpack(a.input);
        c.font_path = find_pack_font(c.pack, a.input, a.font);
    } else {
        c.font_path = a.input;
    }
    if (pack_input && !c.font_path.empty()) inputs.push_back({"the font", c.font_path});
    if (!a.style.empty()) {
        c.style_path = a.style;
        c.style_text = read_bounded_file(a.style, kMaxStyleFileBytes, "style file");
        const StyleGraph g = read_style_file(a.style); // refused now, not in the page
        inputs.push_back({"--style", a.style});
        for (const StyleImage& im : g.images)
            inputs.push_back({"the style file's image", im.path});
    }
    check_output_set(outputs, inputs); // before a font's bake
    if (!pack_input) c.pack = quick_pack(a);
    c.pack_out = a.out;
    c.style_out = a.style_out;
    for (const NamedFile& f : inputs)
        c.inputs.push_back(f.path);
    studio::Session session(std::move(c));
    studio::StudioServer server(session, a.port);
    std::printf("noc studio: %s (%zu glyphs)\nopen %s\n", a.input.c_str(),
                session.config().pack.glyphs.size(), server.url().c_str());
    std::fflush(stdout);
    server.run();
    return 0;
}

} // namespace

Command studio_command() {
    return {"studio", "the procedural editor: a local web page to type, style, paint and edit",
            "INPUT is a pack, or a font: its --chars are baked first with --iterations steps.\n"
            "Serves one page on 127.0.0.1 (never another interface) and prints its address with\n"
            "a random token that every request must carry; Host and Origin must name that\n"
            "address. Edits stay in memory until the page saves them: the pack to -o, the style\n"
            "to --style-out (neither may be an input). Image nodes read files only from the\n"
            "--style file's folder. The JSON API: docs/studio.md.\n",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<StudioArgs>();
                app.add_option("INPUT", a->input,
                               "the pack to edit (.nocpack), or a font whose --chars are baked")
                    ->required()
                    ->type_name("PACK|FONT");
                add_text(app, "--font", a->font, "the font to shape with", "FILE");
                add_face(app, a->face);
                add_text(app, "--style", a->style, "the style graph the page starts from", "FILE");
                add_out(app, a->out, "OUT.nocpack", "where the page saves the edited pack")
                    ->required(false);
                add_text(app, "--style-out", a->style_out, "where the page saves the style",
                         "FILE");
                add_int(app, "--port", a->port, 0, 65535, "the port (0: a free one)", "N");
                a->chars_option =
                    add_text(app, "--chars", a->chars, "a font's characters to bake", "CHARS");
                a->iterations_option = add_int(app, "--iterations", a->iterations, 1, 100000,
                                               "a font's training steps (a quick bake)");
                add_device(app, a->device);
                return [a] { return run_studio(*a); };
            }};
}

} // namespace noc::cli

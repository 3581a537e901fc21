// noc studio: the procedural editor (docs/studio.md) as a local web page: a server on 127.0.0.1
// over one pack, its font and a style, writing only where -o and --style-out say.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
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
    std::string pack, font, style, out, style_out, device;
    int port = 0, face = 0;
};

int run_studio(const StudioArgs& a) {
    studio::StudioConfig c;
    c.pack_path = a.pack;
    c.pack = read_nocpack(a.pack);
    c.font_path = find_pack_font(c.pack, a.pack, a.font);
    c.face = a.face;
    c.device = a.device;
    std::vector<NamedFile> inputs = {{"PACK", a.pack}};
    if (!c.font_path.empty()) inputs.push_back({"the font", c.font_path});
    if (!a.style.empty()) {
        c.style_path = a.style;
        c.style_text = read_bounded_file(a.style, kMaxStyleFileBytes, "style file");
        const StyleGraph g = read_style_file(a.style); // refused now, not in the page
        inputs.push_back({"--style", a.style});
        for (const StyleImage& im : g.images)
            inputs.push_back({"the style file's image", im.path});
    }
    check_output_set({{"-o", a.out}, {"--style-out", a.style_out}}, inputs);
    c.pack_out = a.out;
    c.style_out = a.style_out;
    for (const NamedFile& f : inputs)
        c.inputs.push_back(f.path);
    studio::Session session(std::move(c));
    studio::StudioServer server(session, a.port);
    std::printf("noc studio: %s (%zu glyphs)\nopen %s\n", a.pack.c_str(),
                session.config().pack.glyphs.size(), server.url().c_str());
    std::fflush(stdout);
    server.run();
    return 0;
}

} // namespace

Command studio_command() {
    return {"studio", "the procedural editor: a local web page to type, style, paint and edit",
            "Serves one page on 127.0.0.1 (never another interface) and prints its address with\n"
            "a random token that every request must carry; Host and Origin must name that\n"
            "address. Edits stay in memory until the page saves them: the pack to -o, the style\n"
            "to --style-out (neither may be an input). Image nodes read files only from the\n"
            "--style file's folder. The JSON API: docs/studio.md.\n",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<StudioArgs>();
                app.add_option("PACK", a->pack, "the pack to edit")->required();
                add_text(app, "--font", a->font, "the font to shape with", "FILE");
                add_face(app, a->face);
                add_text(app, "--style", a->style, "the style graph the page starts from", "FILE");
                add_out(app, a->out, "OUT.nocpack", "where the page saves the edited pack")
                    ->required(false);
                add_text(app, "--style-out", a->style_out, "where the page saves the style",
                         "FILE");
                add_int(app, "--port", a->port, 0, 65535, "the port (0: a free one)", "N");
                add_device(app, a->device);
                return [a] { return run_studio(*a); };
            }};
}

} // namespace noc::cli

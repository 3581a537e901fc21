// noc atlas: an SDF glyph atlas of a pack (re-inferred at any size) or a font (exact), with
// msdf-atlas-gen JSON and BMFont metadata (atlas/atlas_metadata.hpp).
#include "noc/atlas/atlas_builder.hpp"
#include "noc/atlas/atlas_files.hpp"
#include "noc/atlas/atlas_metadata.hpp"
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/cli/pack_files.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/charset_file.hpp"
#include "noc/pipeline/pack_font.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

namespace noc::cli {

namespace {

std::string extension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

struct AtlasArgs {
    std::string input, out, json, fnt, bmfont_json, format, yorigin = "bottom", chars, charset,
                                                            font, device, backend, type = "sdf";
    double size = 32, pxrange = 4;
    int padding = 0, max_page = 2048, face = 0;
    bool no_kerning = false;
    CLI::Option *chars_option = nullptr, *charset_option = nullptr;
};

AtlasFormat parse_format(const AtlasArgs& a) {
    const std::string& out = a.out;
    const std::string ext = extension(out);
    if (ext != ".png" && ext != ".exr") fail("-o must name a .png or .exr file, not " + out);
    std::string f = !a.format.empty() ? a.format : ext == ".exr" ? "exr" : "png8";
    AtlasFormat format;
    if (f == "png8")
        format = AtlasFormat::Png8;
    else if (f == "png16")
        format = AtlasFormat::Png16;
    else if (f == "exr")
        format = AtlasFormat::Exr;
    else
        fail("--format takes png8, png16 or exr, not '" + f + "'");
    if ((format == AtlasFormat::Exr) != (ext == ".exr"))
        fail("--format " + f + " does not match the file name " + out);
    return format;
}

// A pack by its magic ("NOCPACK\0"), whatever its file is called; anything else is a font.
bool starts_like_pack(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[8] = {};
    return in.read(magic, 8) && std::memcmp(magic, "NOCPACK", 8) == 0;
}

// i when `path` is named as page i > 0 of `out` would be, else 0.
std::size_t page_number(const std::string& out, const std::string& path) {
    const std::filesystem::path o(out), p(path);
    const std::string stem = o.stem().string() + "-", name = p.filename().string(),
                      ext = o.extension().string();
    if (name.size() <= stem.size() + ext.size() || name.compare(0, stem.size(), stem) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
        return 0;
    const std::string digits = name.substr(stem.size(), name.size() - stem.size() - ext.size());
    if (digits.size() > 6 || digits[0] == '0' ||
        digits.find_first_not_of("0123456789") != std::string::npos)
        return 0;
    const std::size_t page = std::stoul(digits);
    return same_file(atlas_page_path(out, page), path) ? page : 0;
}

int run_atlas(const AtlasArgs& a) {
    const std::string& input = a.input;
    const std::string& out = a.out;
    const AtlasFormat format = parse_format(a);
    AtlasOptions options;
    options.settings.type = parse_atlas_type(a.type);
    options.settings.size = a.size;
    options.settings.pxrange = a.pxrange;
    options.settings.padding = a.padding;
    options.settings.max_page = a.max_page;
    options.kerning = !a.no_kerning;
    const YOrigin y_origin = a.yorigin == "top" ? YOrigin::Top : YOrigin::Bottom;
    const int face = a.face;
    std::vector<char32_t> chars;
    if (given(a.chars_option)) {
        chars = parse_char_set(a.chars);
        if (chars.empty()) fail("--chars is empty");
    }
    if (given(a.charset_option)) {
        std::vector<char32_t> more = read_charset_file(a.charset);
        if (more.empty()) fail("the --charset file lists no character");
        chars.insert(chars.end(), more.begin(), more.end());
    }

    // Inputs read and outputs reserved before any device work.
    const bool from_pack = extension(input) == ".nocpack" || starts_like_pack(input);
    std::optional<NocPack> pack;
    std::string font_path = input;
    if (from_pack) {
        pack = read_nocpack(input);
        // --font, else the pack's embedded font (""), else a file beside the pack.
        font_path = find_pack_font(*pack, input, a.font);
    } else if (chars.empty()) {
        chars = parse_char_set(" -~"); // printable ASCII
    }
    const FontFace font =
        from_pack && font_path.empty()
            ? FontFace(pack->font_file, input + " (embedded font)",
                       pack->has_font_identity ? static_cast<int>(pack->font.face_index) : face)
            : FontFace(font_path, pack && pack->has_font_identity
                                      ? static_cast<int>(pack->font.face_index)
                                      : face);
    if (from_pack) check_pack_font(*pack, input, font.bytes(), font.path());
    if (!from_pack)
        for (char32_t c : chars)
            if (!font.has_char(c))
                throw Error(ErrorKind::MissingGlyph,
                            font_path + ": no glyph for " + codepoint_label(c));
    std::vector<std::string> inputs{input};
    if (!font_path.empty() && font_path != input) inputs.push_back(font_path);
    if (given(a.charset_option)) inputs.push_back(a.charset);
    // Every output distinct from the inputs and from each other, the later pages included
    // (a metadata file named like "<stem>-<i><ext>" beside -o would be page i).
    std::vector<NamedFile> outputs{
        {"-o", out}, {"--json", a.json}, {"--fnt", a.fnt}, {"--bmfont-json", a.bmfont_json}};
    for (std::size_t m = 1; m < 4; ++m)
        if (const std::size_t page = page_number(out, outputs[m].path))
            outputs.push_back({"-o's page " + std::to_string(page), atlas_page_path(out, page)});
    check_output_set(outputs, {{"INPUT", input},
                               {"--font", font_path},
                               {"--charset", given(a.charset_option) ? a.charset : ""}});
    // Page 0 and the metadata now; further pages, known once the boxes are packed, beside it
    // after the work.
    AtlasOutputs files({out, a.json, a.fnt, a.bmfont_json, format, y_origin}, inputs);

    ProfiledRuntime rt(a.device);
    Atlas atlas = from_pack ? atlas_from_pack(rt, *pack, font, chars, options,
                                              parse_pool_backend(a.backend, rt.info()))
                            : atlas_from_font(rt, font, chars, options);
    files.write(atlas);
    std::size_t boxes = 0;
    for (const AtlasGlyph& g : atlas.layout.glyphs)
        boxes += g.has_box();
    std::printf("device: %s\n%s: %zu glyphs (%zu boxes) at %g px/em, range %g px -> %zu page(s) "
                "of %dx%d, %zu kerning pairs%s\n",
                rt.info().name.c_str(), atlas_type_name(options.settings.type),
                atlas.layout.glyphs.size(), boxes, options.settings.size, options.settings.pxrange,
                atlas.layout.pages.size(), atlas.layout.pages[0].width,
                atlas.layout.pages[0].height, atlas.kerning.size(),
                atlas.kerning_truncated ? " (kerning: first 512 glyphs only)" : "");
    return 0;
}

} // namespace

Command atlas_command() {
    return {"atlas", "an SDF or MSDF glyph atlas with msdf-atlas-gen JSON and BMFont metadata",
            "From a pack every glyph is re-inferred at the atlas's scale; from a font the SDF is\n"
            "exact. A pack's font (for bounds, metrics and kerning) is found as noc render finds\n"
            "it. Pages beyond the first are written beside it: atlas-1.png, atlas-2.png, ...\n"
            "psdf, msdf and mtsdf are measured from the font's outlines, edge-coloured so that\n"
            "every corner separates two channels (mtsdf's alpha: the pack's field, or exact).\n",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<AtlasArgs>();
                app.add_option("INPUT", a->input, "a pack, or a font file")->required();
                add_out(app, a->out, "ATLAS.png", "the page image (.png or .exr)");
                add_text(app, "--json", a->json, "msdf-atlas-gen's JSON", "ATLAS.json")->required();
                add_text(app, "--fnt", a->fnt, "BMFont text too", "F.fnt");
                add_text(app, "--bmfont-json", a->bmfont_json, "BMFont JSON too", "F.json");
                add_number(app, "--size", a->size, kMinAtlasSize, kMaxAtlasSize,
                           "atlas pixels per em", "PX");
                add_number(app, "--pxrange", a->pxrange, kMinPxRange, kMaxPxRange,
                           "the distance range's full width, in atlas pixels", "PX");
                add_int(app, "--padding", a->padding, 0, kMaxPadding,
                        "empty pixels around each box beyond the range", "PX");
                add_choice(app, "--format", a->format, {"png8", "png16", "exr"},
                           "the page's pixels (default: png8, exr for an .exr name)");
                add_choice(app, "--yorigin", a->yorigin, {"bottom", "top"},
                           "where y = 0 is, and which way y grows");
                add_choice(app, "--type", a->type, {"sdf", "psdf", "msdf", "mtsdf"},
                           "msdf-atlas-gen's atlas type: one channel (sdf, psdf), RGB (msdf) or "
                           "RGBA (mtsdf, alpha the true SDF)");
                a->chars_option = add_text(app, "--chars", a->chars,
                                           "the characters (default: a pack's glyphs, a font's "
                                           "printable ASCII); the space is always added",
                                           "CHARS");
                a->charset_option = add_text(
                    app, "--charset", a->charset,
                    "more characters from a file in msdf-atlas-gen's charset syntax", "FILE");
                add_int(app, "--max-page", a->max_page, kMinPageSide, kMaxPageSide,
                        "the largest page side", "PX");
                add_text(app, "--font", a->font, "a pack's font", "FILE");
                add_face(app, a->face);
                app.add_flag("--no-kerning", a->no_kerning, "no kerning pairs");
                add_backend(app, a->backend);
                add_device(app, a->device);
                add_profile(app);
                return [a] { return run_atlas(*a); };
            }};
}

} // namespace noc::cli

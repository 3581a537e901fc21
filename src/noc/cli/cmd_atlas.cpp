// noc atlas: an SDF glyph atlas of a pack (re-inferred at any size) or a font (exact), with
// msdf-atlas-gen JSON and BMFont metadata (atlas/atlas_metadata.hpp).
#include "noc/atlas/atlas_builder.hpp"
#include "noc/atlas/atlas_metadata.hpp"
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/cli/pack_files.hpp"
#include "noc/font/char_set.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

namespace noc::cli {

namespace {

enum class AtlasFormat { Png8, Png16, Exr };

std::string extension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

AtlasFormat parse_format(const Args& args, const std::string& out) {
    const std::string ext = extension(out);
    if (ext != ".png" && ext != ".exr") Args::fail("noc atlas: -o must name a .png or .exr file");
    std::string f = args.get("--format", ext == ".exr" ? "exr" : "png8");
    AtlasFormat format;
    if (f == "png8")
        format = AtlasFormat::Png8;
    else if (f == "png16")
        format = AtlasFormat::Png16;
    else if (f == "exr")
        format = AtlasFormat::Exr;
    else
        Args::fail("noc atlas: --format takes png8, png16 or exr, not '" + f + "'");
    if ((format == AtlasFormat::Exr) != (ext == ".exr"))
        Args::fail("noc atlas: --format " + f + " does not match the file name " + out);
    return format;
}

// A pack by its magic ("NOCPACK\0"), whatever its file is called; anything else is a font.
bool starts_like_pack(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[8] = {};
    return in.read(magic, 8) && std::memcmp(magic, "NOCPACK", 8) == 0;
}

// Page 0 is the -o file; page i > 0 is "<stem>-<i><ext>" beside it.
std::string page_path(const std::string& out, std::size_t page) {
    if (page == 0) return out;
    std::filesystem::path p(out);
    return (p.parent_path() /
            (p.stem().string() + "-" + std::to_string(page) + p.extension().string()))
        .string();
}

void write_page(PendingOutput& out, const std::vector<float>& pixels, const AtlasPage& page,
                AtlasFormat format) {
    if (format == AtlasFormat::Exr)
        out.commit_with([&](const std::string& tmp) {
            write_exr(tmp, pixels.data(), page.width, page.height, 1);
        });
    else
        write_png(out, pixels.data(), page.width, page.height, 1,
                  format == AtlasFormat::Png8 ? PngDepth::Bits8 : PngDepth::Bits16);
}

} // namespace

int cmd_atlas(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"-o", "--out", "--json", "--fnt", "--bmfont-json", "--size", "--pxrange",
               "--padding", "--format", "--yorigin", "--chars", "--max-page", "--font", "--face",
               "--device", "--backend"},
              {"--no-kerning"});
    if (args.positional().size() != 1) Args::fail("noc atlas: give one PACK or FONT");
    const std::string input = args.positional()[0];
    std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (out.empty()) Args::fail("noc atlas: -o ATLAS.png is required");
    if (!args.has("--json")) Args::fail("noc atlas: --json ATLAS.json is required");
    const AtlasFormat format = parse_format(args, out);
    AtlasOptions options;
    options.settings.size = args.get_double("--size", 32, kMinAtlasSize, kMaxAtlasSize);
    options.settings.pxrange = args.get_double("--pxrange", 4, kMinPxRange, kMaxPxRange);
    options.settings.padding = static_cast<int>(args.get_int("--padding", 0, 0, kMaxPadding));
    options.settings.max_page =
        static_cast<int>(args.get_int("--max-page", 2048, kMinPageSide, kMaxPageSide));
    options.kerning = !args.flag("--no-kerning");
    std::string yo = args.get("--yorigin", "bottom");
    if (yo != "bottom" && yo != "top")
        Args::fail("noc atlas: --yorigin takes bottom or top, not '" + yo + "'");
    const YOrigin y_origin = yo == "top" ? YOrigin::Top : YOrigin::Bottom;
    const int face = static_cast<int>(args.get_int("--face", 0, 0, 65535));
    std::vector<char32_t> chars;
    if (args.has("--chars")) {
        chars = parse_char_set(args.get("--chars"));
        if (chars.empty()) Args::fail("noc atlas: --chars is empty");
    }

    // Inputs read and outputs reserved before any device work.
    const bool from_pack = extension(input) == ".nocpack" || starts_like_pack(input);
    std::optional<NocPack> pack;
    std::string font_path = input;
    if (from_pack) {
        pack = read_nocpack(input);
        // --font, else the pack's embedded font (""), else a file beside the pack.
        font_path = find_pack_font(*pack, input, args.get("--font"));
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
    std::vector<std::unique_ptr<PendingOutput>> meta;
    std::vector<std::string> meta_kinds;
    for (const char* flag : {"--json", "--fnt", "--bmfont-json"})
        if (args.has(flag)) {
            meta.push_back(std::make_unique<PendingOutput>(args.get(flag), inputs));
            meta_kinds.push_back(flag);
        }
    // Page 0 now; further pages, known once the boxes are packed, beside it after the work.
    std::vector<std::unique_ptr<PendingOutput>> pages;
    pages.push_back(std::make_unique<PendingOutput>(out, inputs));

    Runtime rt(args.get("--device"));
    Atlas atlas = from_pack ? atlas_from_pack(rt, *pack, font, chars, options,
                                              parse_pool_backend(args.get("--backend"), rt.info()))
                            : atlas_from_font(rt, font, chars, options);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < atlas.layout.pages.size(); ++i) {
        if (i > 0) pages.push_back(std::make_unique<PendingOutput>(page_path(out, i), inputs));
        names.push_back(std::filesystem::path(page_path(out, i)).filename().string());
    }
    for (std::size_t i = 0; i < pages.size(); ++i)
        write_page(*pages[i], atlas.images.pages[i], atlas.layout.pages[i], format);
    for (std::size_t i = 0; i < meta.size(); ++i) {
        std::string text = meta_kinds[i] == "--json"  ? msdf_atlas_json(atlas, y_origin, names)
                           : meta_kinds[i] == "--fnt" ? bmfont_text(atlas, names)
                                                      : bmfont_json(atlas, names);
        meta[i]->commit(text.data(), text.size());
    }
    std::size_t boxes = 0;
    for (const AtlasGlyph& g : atlas.layout.glyphs)
        boxes += g.has_box();
    std::printf("device: %s\n%zu glyphs (%zu boxes) at %g px/em, range %g px -> %zu page(s) of "
                "%dx%d, %zu kerning pairs%s\n",
                rt.info().name.c_str(), atlas.layout.glyphs.size(), boxes, options.settings.size,
                options.settings.pxrange, atlas.layout.pages.size(), atlas.layout.pages[0].width,
                atlas.layout.pages[0].height, atlas.kerning.size(),
                atlas.kerning_truncated ? " (kerning: first 512 glyphs only)" : "");
    return 0;
}

} // namespace noc::cli

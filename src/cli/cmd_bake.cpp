// noc bake / info / infer: train one NOC per glyph into a .nocpack, describe a pack, and infer
// a pack's textures.
#include "args.hpp"
#include "bake_job.hpp"
#include "char_set.hpp"
#include "commands.hpp"
#include "noc/image_io.hpp"
#include "noc/model_error.hpp"
#include "noc/model_kernels.hpp"
#include "noc/nocpack.hpp"
#include "noc/prepared_glyph.hpp"
#include "noc/trainer.hpp"
#include "progress.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace noc::cli {

int cmd_bake(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"--chars", "-o", "--out", "--iterations", "--batch", "--seed", "--device", "--face",
               "--group", "--lr", "--mix", "--near-offset"},
              {"--no-error-report"});
    if (args.positional().size() != 1) Args::fail("noc bake: give exactly one FONT file");
    std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (out.empty()) Args::fail("noc bake: -o FILE.nocpack is required");
    std::vector<char32_t> chars = parse_char_set(args.get("--chars", "A-Za-z0-9"));
    if (chars.empty()) Args::fail("noc bake: --chars is empty");
    TrainSettings ts;
    ts.iterations = static_cast<int>(args.get_int("--iterations", ts.iterations, 1, 1000000));
    ts.batch = static_cast<int>(args.get_int("--batch", ts.batch, 32, 1 << 24));
    ts.seed = static_cast<std::uint64_t>(args.get_int("--seed", 1, 0, 0x7FFFFFFF));
    if (args.has("--lr")) ts.lr = std::atof(args.get("--lr").c_str());
    if (args.has("--mix")) {
        // CENTRES,NEAR,BAND percentages of each batch (the band takes the rest).
        double c = -1, n = -1, b = -1;
        char tail = 0;
        if (std::sscanf(args.get("--mix").c_str(), "%lf,%lf,%lf%c", &c, &n, &b, &tail) != 3 ||
            c < 0 || n < 0 || b < 0 || std::fabs(c + n + b - 100) > 1e-6)
            Args::fail("noc bake: --mix wants CENTRES,NEAR,BAND percentages summing to 100");
        ts.frac_centres = c / 100;
        ts.frac_near = n / 100;
    }
    if (args.has("--near-offset")) {
        ts.pool.near_offset = std::atof(args.get("--near-offset").c_str());
        if (!(ts.pool.near_offset > 0 && ts.pool.near_offset <= 64))
            Args::fail("noc bake: --near-offset wants texels in (0, 64]");
    }
    ts.validate();
    int face = static_cast<int>(args.get_int("--face", 0, 0, 65535));
    int group = static_cast<int>(args.get_int("--group", 0, 0, 1000000));

    FontFace font(args.positional()[0], face);
    std::vector<PreparedGlyph> glyphs;
    for (char32_t c : chars)
        glyphs.push_back(prepare_glyph(font, c));

    Runtime rt(args.get("--device"));
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());
    ModelConfig config;
    std::printf("model: %s\n", config.describe().c_str());
    std::printf("training %zu glyphs of %s: %d iterations, batch %d, seed %llu\n", glyphs.size(),
                font.stem().c_str(), ts.iterations, ts.batch,
                static_cast<unsigned long long>(ts.seed));
    std::fflush(stdout);

    BakeOutput b = bake_font(rt, font, glyphs, ts, group, !args.flag("--no-error-report"));
    const NocPack& pack = b.pack;
    CacheBufferLayout layout(pack.config, static_cast<std::uint32_t>(pack.glyphs.size()));
    const std::uint32_t N = static_cast<std::uint32_t>(pack.glyphs.size());
    double train_s = b.train_seconds;
    const std::vector<ModelErrorReport>& reports = b.errors;
    write_nocpack(out, pack);
    std::printf("wrote %s: %u glyphs, %.1f MiB of parameters, trained in %s\n", out.c_str(), N,
                double(layout.total_bytes()) / (1 << 20), format_duration(train_s).c_str());
    if (!reports.empty()) print_error_summary(font.stem().c_str(), merge_reports(reports));
    return 0;
}

int cmd_info(int argc, char** argv) {
    Args args(argc, argv, 2, {}, {"--glyphs"});
    if (args.positional().size() != 1) Args::fail("noc info: give one FILE.nocpack");
    NocPack p = read_nocpack(args.positional()[0]);
    CacheBufferLayout layout(p.config, static_cast<std::uint32_t>(p.glyphs.size()));
    std::printf("%s\n", args.positional()[0].c_str());
    std::printf("  font: %s (%s), %g units per em\n", p.font_name.c_str(), p.font_family.c_str(),
                p.units_per_em);
    std::printf("  glyphs: %zu, textures %ux%u, margin %g, spread %g texels\n", p.glyphs.size(),
                p.texture_size, p.texture_size, p.margin, p.spread);
    std::printf("  model: %s\n", p.config.describe().c_str());
    std::printf("  cache buffer: %zu components, %.2f MiB\n", layout.components().size(),
                double(layout.total_bytes()) / (1 << 20));
    for (const auto& kv : p.settings)
        std::printf("  %s: %s\n", kv.first.c_str(), kv.second.c_str());
    std::string cps;
    for (const PackGlyph& g : p.glyphs) {
        char32_t c = g.codepoint;
        if (c >= 0x20 && c < 0x7F)
            cps += static_cast<char>(c);
        else
            cps += "[" + codepoint_label(c) + "]";
    }
    std::printf("  characters: %s\n", cps.c_str());
    if (args.flag("--glyphs"))
        for (const PackGlyph& g : p.glyphs)
            std::printf("  %s glyph %u: advance %g, bearing (%g, %g), size %gx%g, fit scale %g "
                        "offset (%g, %g)\n",
                        codepoint_label(g.codepoint).c_str(), g.glyph_index, g.advance, g.bearing_x,
                        g.bearing_y, g.width, g.height, g.fit_scale, g.fit_offset_x,
                        g.fit_offset_y);
    return 0;
}

int cmd_infer(int argc, char** argv) {
    Args args(argc, argv, 2, {"--out", "--device"}, {});
    if (args.positional().size() != 1) Args::fail("noc infer: give one FILE.nocpack");
    if (!args.has("--out")) Args::fail("noc infer: --out DIR is required");
    NocPack p = read_nocpack(args.positional()[0]);
    Runtime rt(args.get("--device"));
    CacheBufferLayout layout(p.config, static_cast<std::uint32_t>(p.glyphs.size()));
    int S = static_cast<int>(p.texture_size);
    std::vector<float> tex = infer_textures(rt, layout, p.params, p.masks, S);
    std::filesystem::path dir = std::filesystem::path(args.get("--out")) / p.font_name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(ErrorKind::Io, dir.string() + ": cannot create directory: " + ec.message());
    std::size_t n = static_cast<std::size_t>(S) * S;
    for (std::size_t g = 0; g < p.glyphs.size(); ++g) {
        std::string base = (dir / codepoint_label(p.glyphs[g].codepoint)).string();
        write_png(base + ".png", tex.data() + g * n, S, S, 1, PngDepth::Bits16);
        write_exr(base + ".exr", tex.data() + g * n, S, S, 1);
    }
    std::printf("device: %s\n%zu textures -> %s\n", rt.info().name.c_str(), p.glyphs.size(),
                dir.string().c_str());
    return 0;
}

} // namespace noc::cli

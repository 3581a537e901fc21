// noc eval: the offline evaluation (the paper's Table 1) of eval/evaluation.hpp. Bakes the fonts
// unless --packs gives their packs, then writes renders, residuals, metrics.json and the figure,
// and prints the table.
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/eval/evaluation.hpp"
#include "noc/font/char_set.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <map>

namespace noc::cli {

int cmd_eval(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"--fonts", "--packs", "--chars", "--out", "--iterations", "--batch", "--seed",
               "--infer-size", "--device", "--backend", "--word"},
              {}, {"--fonts", "--packs"});
    std::vector<std::string> fonts = args.all("--fonts");
    for (const std::string& p : args.positional())
        fonts.push_back(p);
    if (fonts.empty())
        Args::fail("noc eval: --fonts FONT... is required (the outlines are the references)");
    if (!args.has("--out")) Args::fail("noc eval: --out DIR is required");
    std::vector<char32_t> chars = parse_char_set(args.get("--chars", "A-Za-z0-9"));
    EvalSettings settings;
    settings.infer_size = static_cast<int>(args.get_int("--infer-size", 0, 8, 2048));
    BakeOptions bake_options;
    bake_options.measure_accuracy = false;
    TrainSettings& ts = bake_options.training;
    ts.iterations = static_cast<int>(args.get_int("--iterations", ts.iterations, 1, 1000000));
    ts.batch = static_cast<int>(args.get_int("--batch", ts.batch, 32, 1 << 24));
    ts.seed = static_cast<std::uint64_t>(args.get_int("--seed", 1, 0, 0x7FFFFFFF));
    ts.validate();
    std::u32string word;
    for (char32_t c : decode_utf8(args.get("--word", "Neuro")))
        word += c;
    const std::string out_dir = args.get("--out");
    // Outputs checked before any bake: the folder, and metrics.json reserved in it.
    check_output_folder(out_dir);
    std::vector<std::string> inputs = fonts;
    for (const std::string& p : args.all("--packs"))
        inputs.push_back(p);
    PendingOutput metrics_file((std::filesystem::path(out_dir) / "metrics.json").string(), inputs);

    Runtime rt(args.get("--device"));
    settings.backend = parse_pool_backend(args.get("--backend"), rt.info());
    std::printf("device: %s (%s); texture pool backend: %s\n", rt.info().name.c_str(),
                rt.info().platform.c_str(), pool_backend_name(settings.backend));

    // Packs by font name, when given.
    std::map<std::string, NocPack> packs;
    std::map<std::string, std::string> pack_paths;
    for (const std::string& p : args.all("--packs")) {
        NocPack pack = read_nocpack(p);
        pack_paths[pack.font_name] = p;
        packs[pack.font_name] = std::move(pack);
    }
    std::vector<EvalFont> runs;
    for (const std::string& path : fonts) {
        FontFace font(path);
        EvalFont run;
        run.stem = font.stem();
        auto it = packs.find(run.stem);
        if (it != packs.end()) {
            // The references are fitted as the pack's models were, from the same font file.
            check_pack_font(it->second, pack_paths[run.stem], font.bytes(), path);
            run.pack = it->second;
            run.glyphs = prepare_glyphs(font, chars, static_cast<int>(run.pack.texture_size),
                                        run.pack.margin);
        } else {
            run.glyphs = prepare_glyphs(font, chars);
            if (!packs.empty())
                throw Error(ErrorKind::InvalidArgument, "noc eval: no pack for font " + run.stem);
            std::printf("baking %s (%zu glyphs, %d iterations)\n", run.stem.c_str(),
                        run.glyphs.size(), ts.iterations);
            std::fflush(stdout);
            run.pack = bake(rt, font, run.glyphs, bake_options).pack;
        }
        runs.push_back(std::move(run));
    }

    if (settings.infer_size == 0) settings.infer_size = static_cast<int>(runs[0].pack.texture_size);
    EvalReport report = evaluate(rt, runs, settings);
    std::printf("batch-fused inference at %dx%d: %zu models, %llu band texels of %llu, %.3f s (%zu "
                "launches)\n",
                settings.infer_size, settings.infer_size, report.glyphs.size(),
                static_cast<unsigned long long>(report.inference.band_texels),
                static_cast<unsigned long long>(report.inference.total_texels),
                report.inference.seconds, report.inference.launches);

    namespace fs = std::filesystem;
    write_glyph_images(out_dir, report, settings);
    std::string json = metrics_json(rt.info().name, settings, runs, report);
    metrics_file.commit(json.data(), json.size());
    std::printf("\n%s", table1_markdown(report.summary).c_str());
    const QualityScores& g = report.summary.reference_gap;
    std::printf(
        "\nthe exact SDF at these texel centres (cache reference) against the vector reference: "
        "PSNR %.2f dB, SSIM %.4f, PxRMSE %.4f x1e-3\n",
        g.psnr, g.ssim, g.rmse * 1e3);
    bool figure =
        write_figure((fs::path(out_dir) / "figure3.png").string(), word, report, settings);
    std::printf("\nwrote %s/metrics.json, renders and residuals per glyph%s\n", out_dir.c_str(),
                figure ? ", and figure3.png"
                       : " (no figure: no character of --word was evaluated)");
    return 0;
}

} // namespace noc::cli

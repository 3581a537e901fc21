// noc eval: the offline evaluation (the paper's Table 1) of eval/evaluation.hpp. Bakes the fonts
// unless --packs gives their packs, then writes renders, residuals, metrics.json and the figure,
// and prints the table.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/eval/eval_methods.hpp"
#include "noc/eval/evaluation.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/font_face.hpp"
#include "noc/pipeline/evaluate_fonts.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace noc::cli {

namespace {

struct EvalArgs {
    std::vector<std::string> fonts, fonts_after, packs;
    std::string out, chars = "A-Za-z0-9", device, backend, word = "Neuro", method = "noc";
    int infer_size = 0;
    long seed = 1;
    TrainSettings training;
    BaselineOptions baselines;
};

// Every file eval writes, checked against its inputs and each other before any bake:
// metrics.json, figure3.png and a folder per font stem (two fonts of one stem would write one
// folder; a stem named like a top-level file would make a folder of it), then each glyph image
// against the inputs (a font or pack inside DIR/<stem>/ named U+XXXX.png would be overwritten).
void check_eval_outputs(const std::string& out_dir, const std::vector<std::string>& fonts,
                        const std::vector<std::string>& packs, const std::vector<char32_t>& chars,
                        const std::vector<EvalMethod>& methods) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::u8path(out_dir);
    std::vector<NamedFile> inputs;
    for (const std::string& f : fonts)
        inputs.push_back({"FONT", f});
    for (const std::string& p : packs)
        inputs.push_back({"--packs", p});
    std::vector<NamedFile> top = {{"DIR's metrics.json", (dir / "metrics.json").string()}};
    if (std::find(methods.begin(), methods.end(), EvalMethod::Noc) != methods.end())
        top.push_back({"DIR's figure3.png", (dir / "figure3.png").string()});
    for (const std::string& f : fonts)
        top.push_back({"the glyph image folder of " + f, (dir / fs::u8path(f).stem()).string()});
    check_output_set(top, inputs);
    for (const std::string& f : fonts)
        for (char32_t c : chars)
            for (EvalMethod m : methods) {
                const std::string suffix =
                    m == EvalMethod::Noc ? "" : std::string(".") + eval_method_name(m);
                const fs::path base = dir / fs::u8path(f).stem() / (codepoint_label(c) + suffix);
                // One output at a time: the glyph images are distinct by construction.
                check_output_set({{"the glyph image", base.string() + ".png"}}, inputs);
                check_output_set({{"the glyph residual", base.string() + ".residual.png"}}, inputs);
            }
}

int run_eval(const EvalArgs& a) {
    std::vector<std::string> fonts = a.fonts;
    fonts.insert(fonts.end(), a.fonts_after.begin(), a.fonts_after.end());
    if (fonts.empty()) fail("--fonts FONT... is required (the outlines are the references)");
    std::vector<char32_t> chars = parse_char_set(a.chars);
    const std::vector<EvalMethod> methods = parse_eval_methods(a.method);
    const bool noc = std::find(methods.begin(), methods.end(), EvalMethod::Noc) != methods.end();
    BaselineOptions baselines = a.baselines;
    baselines.nerf.validate();
    baselines.gauss.validate();
    baselines.gauss_training.validate();
    EvalSettings settings;
    settings.infer_size = a.infer_size;
    BakeOptions bake_options;
    bake_options.measure_accuracy = false;
    TrainSettings& ts = bake_options.training;
    ts = a.training;
    ts.seed = static_cast<std::uint64_t>(a.seed);
    ts.validate();
    // The NeRF-MLP learns from the NOC's samples with the NOC's settings.
    baselines.nerf_training = ts;
    std::u32string word;
    for (char32_t c : decode_utf8(a.word))
        word += c;
    const std::string& out_dir = a.out;
    // Outputs checked before any bake: every file against the inputs, the folder, and
    // metrics.json reserved in it.
    check_eval_outputs(out_dir, fonts, a.packs, chars, methods);
    check_output_folder(out_dir);
    std::vector<std::string> inputs = fonts;
    for (const std::string& p : a.packs)
        inputs.push_back(p);
    PendingOutput metrics_file((std::filesystem::path(out_dir) / "metrics.json").string(), inputs);

    ProfiledRuntime rt(a.device);
    settings.backend = parse_pool_backend(a.backend, rt.info());
    std::printf("device: %s (%s); texture pool backend: %s\n", rt.info().name.c_str(),
                rt.info().platform.c_str(), pool_backend_name(settings.backend));

    const std::vector<EvalFont> runs = evaluation_fonts(rt, fonts, a.packs, chars, methods,
                                                        bake_options, [](const std::string& l) {
                                                            std::printf("%s\n", l.c_str());
                                                            std::fflush(stdout);
                                                        });
    if (settings.infer_size == 0)
        settings.infer_size =
            noc ? static_cast<int>(runs[0].pack.texture_size) : runs[0].glyphs.at(0).fit.size;
    for (EvalMethod m : methods)
        if (m != EvalMethod::Noc) {
            std::printf("training the %s baseline on every font's glyphs\n", eval_method_title(m));
            std::fflush(stdout);
        }
    EvalReport report = evaluate(rt, runs, settings, methods, baselines);
    if (noc)
        std::printf("batch-fused inference at %dx%d: %zu models, %llu band texels of %llu, %.3f s "
                    "(%zu launches)\n",
                    settings.infer_size, settings.infer_size, report.glyphs.size(),
                    static_cast<unsigned long long>(report.inference.band_texels),
                    static_cast<unsigned long long>(report.inference.total_texels),
                    report.inference.seconds, report.inference.launches);

    namespace fs = std::filesystem;
    write_glyph_images(out_dir, report, settings);
    std::string json = metrics_json(rt.info().name, settings, runs, report);
    metrics_file.commit(json.data(), json.size());
    if (report.baselines.empty()) {
        std::printf("\n%s", table1_markdown(report.summary).c_str());
    } else {
        std::printf("\n%s\n%s", table1_methods_markdown(report, true).c_str(),
                    table1_methods_markdown(report, false).c_str());
        if (noc)
            std::printf("\n%s: %s\n", eval_method_title(EvalMethod::Noc),
                        runs[0].pack.config.describe().c_str());
        for (const MethodReport& b : report.baselines)
            std::printf("%s: %s; trained in %.1f s, rendered in %.2f s\n",
                        eval_method_title(b.result.method), b.result.model.c_str(),
                        b.result.train_seconds, b.result.render_seconds);
    }
    const QualityScores& g =
        noc ? report.summary.reference_gap : report.baselines.at(0).summary.reference_gap;
    std::printf(
        "\nthe exact SDF at these texel centres (cache reference) against the vector reference: "
        "PSNR %.2f dB, SSIM %.4f, PxRMSE %.4f x1e-3\n",
        g.psnr, g.ssim, g.rmse * 1e3);
    bool figure =
        noc && write_figure((fs::path(out_dir) / "figure3.png").string(), word, report, settings);
    std::printf("\nwrote %s/metrics.json, renders and residuals per glyph%s\n", out_dir.c_str(),
                figure ? ", and figure3.png"
                       : " (no figure: no character of --word was evaluated)");
    return 0;
}

} // namespace

Command eval_command() {
    return {
        "eval", "the offline evaluation (the paper's Table 1), with metrics.json",
        "Bakes each font unless --packs gives its pack, then writes DIR/<font stem>/U+XXXX.png,\n"
        "U+XXXX.residual.png, metrics.json and figure3.png, and prints the table.\n",
        [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<EvalArgs>();
            app.add_option("FONT", a->fonts_after, "more font files (as --fonts)");
            // Not CLI11-required: the fonts may come as positionals instead.
            app.add_option("--fonts", a->fonts, "the font files (the references)")
                ->type_name("FONT");
            add_out(app, a->out, "DIR", "the folder to write into (made if missing)");
            app.add_option("--packs", a->packs,
                           "their packs, matched by font name (default: "
                           "bake each font)")
                ->type_name("PACK");
            add_text(app, "--chars", a->chars, "characters: UTF-8 and ranges such as A-Z", "CHARS");
            TrainSettings& t = a->training;
            add_int(app, "--iterations", t.iterations, 1, 1000000, "training steps of a bake");
            add_int(app, "--batch", t.batch, 32, 1 << 24, "samples per glyph per step");
            add_long(app, "--seed", a->seed, 0, 0x7FFFFFFF, "the bakes' random seed", "S");
            add_int(app, "--infer-size", a->infer_size, 8, 2048,
                    "the inferred textures' size (default: the packs' texture size)")
                ->default_str("");
            add_backend(app, a->backend);
            add_text(app, "--word", a->word, "the word figure3.png shows", "TEXT");
            add_text(app, "--method", a->method,
                     "the methods to compare, comma-separated: noc (the bakes or --packs), nerf "
                     "(a NeRF-style MLP), gauss (2D Gaussian splatting)",
                     "LIST");
            NerfConfig& n = a->baselines.nerf;
            add_int(app, "--nerf-frequencies", n.frequencies, 0, 16,
                    "the NeRF-MLP's encoding octaves");
            add_int(app, "--nerf-hidden", n.hidden, 16, 256,
                    "the NeRF-MLP's hidden width (a multiple of 16)");
            add_int(app, "--nerf-layers", n.hidden_layers, 1, 12, "the NeRF-MLP's hidden layers");
            add_int(app, "--nerf-skip", n.skip, 0, 11, "the NeRF-MLP's skip layer (0: none)");
            add_int(app, "--gauss-count", a->baselines.gauss.count, 1, kMaxGaussians,
                    "2D Gaussians per glyph");
            GaussianSettings& g = a->baselines.gauss_training;
            add_int(app, "--gauss-iterations", g.iterations, 1, 1000000,
                    "the Gaussians' training steps");
            add_int(app, "--gauss-train-size", g.train_size, 8, kMaxGaussianImageSide,
                    "the side of the coverage image the Gaussians are fitted to");
            add_device(app, a->device);
            add_profile(app);
            return [a] { return run_eval(*a); };
        }};
}

} // namespace noc::cli

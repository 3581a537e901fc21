// noc bake: train one NOC per glyph of a font into a .nocpack.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/cli/progress.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/charset_file.hpp"
#include "noc/font/glyph_set.hpp"
#include "noc/pack/pack_shards.hpp"
#include "noc/pipeline/bake_job.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>

namespace noc::cli {

namespace {

void print_accuracy(const char* label, const ModelAccuracy& r) {
    std::printf("%s error (texels): band centres rms %.4f max %.4f | centres within 1.5 rms %.4f "
                "max %.4f | random band rms %.4f max %.4f | random within 1.5 rms %.4f max %.4f\n",
                label, r.centres.rms, r.centres.max, r.centres_near.rms, r.centres_near.max,
                r.random.rms, r.random.max, r.random_near.rms, r.random_near.max);
}

struct BakeArgs {
    std::string font, out, chars = "A-Za-z0-9", charset, closure, glyphs, device, mix, samples;
    std::string model = "default", precision = "fp32", shard, group = "auto";
    bool compress = false, resume = false;
    bool all_glyphs = false, skip_missing = false, no_embed_font = false, no_error_report = false;
    int face = 0;
    long seed = 1;
    TrainSettings training;
    ModelConfig config;
    double spread = kDefaultSpread, margin = kDefaultMargin;
    CLI::Option *chars_option = nullptr, *charset_option = nullptr, *closure_option = nullptr,
                *glyphs_option = nullptr, *mix_option = nullptr, *samples_option = nullptr;
    bool image_loss = false;
    int image_iterations = 1000;
    ImagePhaseSettings image;
    std::vector<CLI::Option*> image_options; // the image phase's settings
    std::vector<CLI::Option*> capacity;      // the model's capacity options
};

void define_bake(CLI::App& app, BakeArgs& a) {
    app.add_option("FONT", a.font, "the font file")->required();
    add_out(app, a.out, "FILE.nocpack", "the pack to write");
    a.chars_option = add_text(app, "--chars", a.chars,
                              "characters: UTF-8 and ranges such as A-Z (the default when no "
                              "other set is given)",
                              "CHARS");
    a.charset_option =
        add_text(app, "--charset", a.charset,
                 "characters from a file in msdf-atlas-gen's charset syntax", "FILE");
    a.closure_option =
        add_text(app, "--closure", a.closure,
                 "every glyph HarfBuzz shapes TEXT into (ligatures included)", "TEXT");
    a.glyphs_option =
        add_text(app, "--glyphs", a.glyphs, "glyph indices and ranges: 3-120,200", "RANGES");
    app.add_flag("--all-glyphs", a.all_glyphs, "every glyph of the font");
    app.add_flag("--skip-missing", a.skip_missing,
                 "leave out the characters the font lacks (listed), rather than refuse");
    app.add_flag("--no-embed-font", a.no_embed_font,
                 "record the font's identity only, not the file itself");
    TrainSettings& t = a.training;
    add_int(app, "--iterations", t.iterations, 1, 1000000, "training steps");
    add_int(app, "--batch", t.batch, 32, 1 << 24,
            "samples per glyph per step (a multiple of " + std::to_string(kBatchQuantum) + ")");
    add_long(app, "--seed", a.seed, 0, 0x7FFFFFFF, "the training's random seed", "S");
    add_text(app, "--group", a.group,
             "glyphs trained per launch set, streamed through one set of buffers (0: all at once; "
             "auto: as many as a quarter of the device's memory holds, at most 256 MiB on a CPU)",
             "N|auto");
    app.add_flag("--resume", a.resume,
                 "go on from OUT.partial, the glyphs a killed bake of the same options finished "
                 "(written after every group)");
    add_text(app, "--shard", a.shard,
             "bake only the K-th of N slices of the glyph set (1-based; noc merge joins the N "
             "parts into the one-process pack)",
             "K/N");
    add_number(app, "--lr", t.lr, 1e-12, 1e30, "Adam's learning rate");
    a.mix_option = add_text(app, "--mix", a.mix,
                            "percentages of each batch: band texel centres, "
                            "near the outline, the band (summing to 100)",
                            "C,N,B");
    a.mix_option->default_str("85,10,5");
    add_number(app, "--spread", a.spread, 1, 24,
               "texels of signed distance the SDF holds each side of the outline (r): room for "
               "wide glows, outlines and shadows of style graphs");
    add_number(app, "--margin", a.margin, 0, 24,
               "texels of empty border the glyph fit leaves inside the 64x64 square");
    add_number(app, "--near-offset", t.samples.near_offset, 1e-6, 64,
               "texels: half of the near points lie this close to the outline");
    a.samples_option =
        add_text(app, "--samples", a.samples,
                 "points drawn once per glyph near the outline and in the band", "NEAR,BAND");
    a.samples_option->default_str(std::to_string(t.samples.near) + "," +
                                  std::to_string(t.samples.band));
    add_face(app, a.face);
    add_device(app, a.device);
    add_profile(app);
    app.add_flag("--no-error-report", a.no_error_report, "skip measuring the models' errors");
    add_choice(app, "--precision", a.precision, {"fp32", "fp16"},
               "how the pack stores the parameters (fp16: half the bytes)");
    app.add_flag("--compress", a.compress, "zlib-compress the pack's parameters");
    ModelConfig& m = a.config;
    a.capacity = {
        add_int(app, "--levels", m.levels, 1, 16, "hash grid levels"),
        add_int(app, "--features", m.features, 1, 8, "features per level"),
        add_int(app, "--base-resolution", m.base_resolution, 1, 4096, "level 0's cells per side"),
        add_number(app, "--level-scale", m.per_level_scale, 1, 4,
                   "each level's resolution "
                   "over the previous one's"),
        add_int(app, "--log2-table-size", m.log2_table_size, 4, 24,
                "log2 of a level's hash "
                "table entries"),
        add_int(app, "--hidden", m.hidden, 16, 256, "hidden layer width (a multiple of 16)"),
        add_int(app, "--hidden-layers", m.hidden_layers, 1, 8, "hidden layers")};
    add_choice(app, "--model", a.model, {"default", "large", "auto"},
               "the capacity: the options above, the large model, or the large one for long "
               "outlines only");
    app.add_flag("--image-loss", a.image_loss,
                 "after the SDF steps, the image phase: pixels of display-size frames fitted to "
                 "the outline's exact coverage (as noc refine)");
    ImagePhaseSettings& im = a.image;
    a.image_options = {
        add_int(app, "--image-iterations", a.image_iterations, 1, 1000000,
                "the image phase's steps"),
        add_number(app, "--image-weight", im.weight, 0, 1e6, "the image loss's weight"),
        add_number(app, "--image-lr", im.lr, 1e-9, 1,
                   "the image phase's learning rate (decayed 10x over it)"),
        add_number(app, "--image-pixels", im.frac_pixels, 0.01, 0.99,
                   "the share of each batch the pixels take"),
        add_int(app, "--image-size", im.display_size, 16, 4096, "the display frame's side, px"),
        add_int(app, "--image-random-sizes", im.random_sizes, 0, 16,
                "more frames per glyph at random sizes")};
}

TrainSettings training_options(const BakeArgs& a) {
    TrainSettings ts = a.training;
    ts.seed = static_cast<std::uint64_t>(a.seed);
    if (given(a.mix_option)) {
        // CENTRES,NEAR,BAND percentages of each batch (the band takes the rest).
        double c = -1, n = -1, b = -1;
        char tail = 0;
        if (std::sscanf(a.mix.c_str(), "%lf,%lf,%lf%c", &c, &n, &b, &tail) != 3 || c < 0 || n < 0 ||
            b < 0 || std::fabs(c + n + b - 100) > 1e-6)
            fail("--mix wants CENTRES,NEAR,BAND percentages summing to 100, not '" + a.mix + "'");
        ts.frac_centres = c / 100;
        ts.frac_near = n / 100;
    }
    if (given(a.samples_option)) {
        // NEAR,BAND: the points drawn once per glyph near the outline and in the band (most of a
        // bake's set-up time and memory for thousands of glyphs; fewer for quick bakes).
        long near = -1, band = -1;
        char tail = 0;
        if (std::sscanf(a.samples.c_str(), "%ld,%ld%c", &near, &band, &tail) != 2 || near < 1 ||
            band < 1 || near > (1L << 22) || band > (1L << 22))
            fail("--samples wants NEAR,BAND point counts, each 1..4194304, not '" + a.samples +
                 "'");
        ts.samples.near = static_cast<int>(near);
        ts.samples.band = static_cast<int>(band);
    }
    // The image phase (--image-loss): its steps after the SDF steps, and its settings.
    if (a.image_loss) {
        ts.image = a.image;
        ts.image.iterations = a.image_iterations;
    } else {
        for (const CLI::Option* o : a.image_options)
            if (given(o)) fail(o->get_name() + " needs --image-loss");
    }
    ts.validate();
    return ts;
}

// The model's capacity, per pack (stored in it; packs of one configuration render together):
// --model chooses it, or the capacity options give it.
ModelChoice model_options(const BakeArgs& a) {
    if (a.model != "default") {
        for (const CLI::Option* f : a.capacity)
            if (given(f))
                fail("--model " + a.model + " chooses the model; leave out " + f->get_name());
        return parse_model_choice(a.model);
    }
    try {
        a.config.validate();
    } catch (const Error& e) {
        fail(e.what());
    }
    return ModelChoice::Given;
}

// What --chars, --charset, --closure, --glyphs and --all-glyphs ask for (--chars A-Za-z0-9
// when none is given).
GlyphSetSpec glyph_set_options(const BakeArgs& a) {
    GlyphSetSpec spec;
    const bool other = given(a.charset_option) || given(a.closure_option) ||
                       given(a.glyphs_option) || a.all_glyphs;
    if (given(a.chars_option) || !other) {
        spec.chars = parse_char_set(a.chars);
        if (spec.chars.empty()) fail("--chars is empty");
    }
    if (given(a.charset_option)) {
        std::vector<char32_t> more = read_charset_file(a.charset);
        if (more.empty()) fail("the --charset file lists no character");
        std::set<char32_t> have(spec.chars.begin(), spec.chars.end());
        for (char32_t c : more)
            if (have.insert(c).second) spec.chars.push_back(c);
    }
    if (given(a.closure_option)) {
        spec.closure = a.closure;
        if (spec.closure.empty()) fail("--closure is empty");
    }
    if (given(a.glyphs_option)) spec.glyph_indices = parse_glyph_ranges(a.glyphs);
    spec.all_glyphs = a.all_glyphs;
    spec.skip_missing = a.skip_missing;
    return spec;
}

// --group: a count, or "auto" (kAutoGroup).
int parse_group(const std::string& v) {
    if (v == "auto") return kAutoGroup;
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || errno == ERANGE || n < 0 || n > 1000000)
        fail("--group expects auto or a count in 0..1000000, got '" + v + "'");
    return static_cast<int>(n);
}

int run_bake(const BakeArgs& a) {
    BakeJob job;
    job.font = a.font;
    job.face = a.face;
    job.out = a.out;
    job.glyphs = glyph_set_options(a);
    if (!a.shard.empty()) job.shard = parse_pack_shard(a.shard);
    job.resume = a.resume;
    job.model = model_options(a);
    job.storage.precision = parse_param_precision(a.precision);
    job.storage.compressed = a.compress;
    BakeOptions& options = job.options;
    options.model = a.config;
    options.embed_font = !a.no_embed_font;
    options.training = training_options(a);
    options.group = parse_group(a.group);
    options.spread = a.spread;
    options.margin = a.margin;
    options.measure_accuracy = !a.no_error_report;
    if (given(a.charset_option)) job.inputs.push_back(a.charset);
    // OUT.partial too: a grouped bake writes its checkpoints there (and --resume reads it).
    check_output_set({{"-o", a.out}, {"-o's checkpoint", bake_partial_path(a.out)}},
                     {{"FONT", a.font}, {"--charset", given(a.charset_option) ? a.charset : ""}});

    std::unique_ptr<ProfiledRuntime> rt;
    const std::string stem = std::filesystem::path(a.font).stem().string(); // FontFace::stem
    ProgressReporter reporter(stem);
    const BakeJobResult r = bake_to_file(
        job,
        [&]() -> Runtime& {
            rt = std::make_unique<ProfiledRuntime>(a.device);
            return *rt;
        },
        [](const std::string& line) {
            std::printf("%s\n", line.c_str());
            std::fflush(stdout);
        },
        std::ref(reporter));
    reporter.finish();
    std::printf("wrote %s: %zu glyphs, %.1f MiB of parameters (%s), trained in %s\n", a.out.c_str(),
                r.glyphs, double(r.param_bytes) / (1 << 20),
                param_storage_name(job.storage).c_str(), format_duration(r.train_seconds).c_str());
    if (!r.accuracy.empty()) print_accuracy(stem.c_str(), merge_accuracy(r.accuracy));
    return 0;
}

} // namespace

Command bake_command() {
    return {"bake", "train one neural outline cache per glyph of a font into a pack",
            "The glyph sets add up in the order --chars, --charset, --closure, --glyphs,\n"
            "--all-glyphs, each glyph once. A character the font lacks is an error before any\n"
            "training, unless --skip-missing.\n",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<BakeArgs>();
                define_bake(app, *a);
                return [a] { return run_bake(*a); };
            }};
}

} // namespace noc::cli

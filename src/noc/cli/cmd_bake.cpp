// noc bake: train one NOC per glyph of a font into a .nocpack.
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/cli/progress.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/charset_file.hpp"
#include "noc/font/glyph_set.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace noc::cli {

namespace {

void print_accuracy(const char* label, const ModelAccuracy& r) {
    std::printf("%s error (texels): band centres rms %.4f max %.4f | centres within 1.5 rms %.4f "
                "max %.4f | random band rms %.4f max %.4f | random within 1.5 rms %.4f max %.4f\n",
                label, r.centres.rms, r.centres.max, r.centres_near.rms, r.centres_near.max,
                r.random.rms, r.random.max, r.random_near.rms, r.random_near.max);
}

TrainSettings training_options(const Args& args) {
    TrainSettings ts;
    ts.iterations = static_cast<int>(args.get_int("--iterations", ts.iterations, 1, 1000000));
    ts.batch = static_cast<int>(args.get_int("--batch", ts.batch, 32, 1 << 24));
    ts.seed = static_cast<std::uint64_t>(args.get_int("--seed", 1, 0, 0x7FFFFFFF));
    ts.lr = args.get_double("--lr", ts.lr, 1e-12, 1e30);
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
    ts.samples.near_offset = args.get_double("--near-offset", ts.samples.near_offset, 1e-6, 64);
    if (args.has("--samples")) {
        // NEAR,BAND: the points drawn once per glyph near the outline and in the band (most of a
        // bake's set-up time and memory for thousands of glyphs; fewer for quick bakes).
        long near = -1, band = -1;
        char tail = 0;
        if (std::sscanf(args.get("--samples").c_str(), "%ld,%ld%c", &near, &band, &tail) != 2 ||
            near < 1 || band < 1 || near > (1L << 22) || band > (1L << 22))
            Args::fail("noc bake: --samples wants NEAR,BAND point counts, each 1..4194304");
        ts.samples.near = static_cast<int>(near);
        ts.samples.band = static_cast<int>(band);
    }
    // The image phase (--image-loss): its steps after the SDF steps, and its settings.
    ImagePhaseSettings& im = ts.image;
    if (args.flag("--image-loss") || args.has("--image-iterations")) {
        im.iterations = static_cast<int>(args.get_int("--image-iterations", 1000, 1, 1000000));
        im.weight = args.get_double("--image-weight", im.weight, 0, 1e6);
        im.lr = args.get_double("--image-lr", im.lr, 1e-9, 1);
        im.frac_pixels = args.get_double("--image-pixels", im.frac_pixels, 0.01, 0.99);
        im.display_size = static_cast<int>(args.get_int("--image-size", im.display_size, 16, 4096));
        im.random_sizes =
            static_cast<int>(args.get_int("--image-random-sizes", im.random_sizes, 0, 16));
    } else {
        for (const char* f : {"--image-weight", "--image-lr", "--image-pixels", "--image-size",
                              "--image-random-sizes"})
            if (args.has(f)) Args::fail(std::string("noc bake: ") + f + " needs --image-loss");
    }
    ts.validate();
    return ts;
}

// The model's capacity, per pack (stored in it; packs of one configuration render together).
ModelConfig model_options(const Args& args, const std::vector<PreparedGlyph>& glyphs) {
    const std::string choice = args.get("--model", "default");
    if (choice != "default" && choice != "large" && choice != "auto")
        Args::fail("noc bake: --model is default, large or auto");
    if (choice != "default") {
        for (const char* f : {"--levels", "--features", "--base-resolution", "--level-scale",
                              "--log2-table-size", "--hidden", "--hidden-layers"})
            if (args.has(f))
                Args::fail(std::string("noc bake: --model ") + choice +
                           " chooses the model; leave out " + f);
        return choice == "large" ? large_model() : choose_model(glyphs);
    }
    ModelConfig m;
    m.levels = static_cast<int>(args.get_int("--levels", m.levels, 1, 16));
    m.features = static_cast<int>(args.get_int("--features", m.features, 1, 8));
    m.base_resolution =
        static_cast<int>(args.get_int("--base-resolution", m.base_resolution, 1, 4096));
    m.per_level_scale = args.get_double("--level-scale", m.per_level_scale, 1, 4);
    m.log2_table_size =
        static_cast<int>(args.get_int("--log2-table-size", m.log2_table_size, 4, 24));
    m.hidden = static_cast<int>(args.get_int("--hidden", m.hidden, 16, 256));
    m.hidden_layers = static_cast<int>(args.get_int("--hidden-layers", m.hidden_layers, 1, 8));
    try {
        m.validate();
    } catch (const Error& e) {
        Args::fail(e.what());
    }
    return m;
}

// What --chars, --charset, --closure, --glyphs and --all-glyphs ask for (--chars A-Za-z0-9
// when none is given).
GlyphSetSpec glyph_set_options(const Args& args) {
    GlyphSetSpec spec;
    const bool other = args.has("--charset") || args.has("--closure") || args.has("--glyphs") ||
                       args.flag("--all-glyphs");
    if (args.has("--chars") || !other) {
        spec.chars = parse_char_set(args.get("--chars", "A-Za-z0-9"));
        if (spec.chars.empty()) Args::fail("noc bake: --chars is empty");
    }
    if (args.has("--charset")) {
        std::vector<char32_t> more = read_charset_file(args.get("--charset"));
        if (more.empty()) Args::fail("noc bake: the --charset file lists no character");
        std::set<char32_t> have(spec.chars.begin(), spec.chars.end());
        for (char32_t c : more)
            if (have.insert(c).second) spec.chars.push_back(c);
    }
    if (args.has("--closure")) {
        spec.closure = args.get("--closure");
        if (spec.closure.empty()) Args::fail("noc bake: --closure is empty");
    }
    if (args.has("--glyphs")) spec.glyph_indices = parse_glyph_ranges(args.get("--glyphs"));
    spec.all_glyphs = args.flag("--all-glyphs");
    spec.skip_missing = args.flag("--skip-missing");
    return spec;
}

// "U+0378-U+0379, U+0380": consecutive code points as ranges.
std::string codepoint_ranges(std::vector<char32_t> cps) {
    std::sort(cps.begin(), cps.end());
    cps.erase(std::unique(cps.begin(), cps.end()), cps.end());
    std::string out;
    for (std::size_t i = 0; i < cps.size();) {
        std::size_t j = i;
        while (j + 1 < cps.size() && cps[j + 1] == cps[j] + 1)
            ++j;
        if (!out.empty()) out += ", ";
        out += codepoint_label(cps[i]);
        if (j > i) out += "-" + codepoint_label(cps[j]);
        i = j + 1;
    }
    return out;
}

} // namespace

int cmd_bake(int argc, char** argv) {
    Args args(
        argc, argv, 2,
        {"--chars",
         "--charset",
         "--closure",
         "--glyphs",
         "-o",
         "--out",
         "--iterations",
         "--batch",
         "--seed",
         "--device",
         "--face",
         "--group",
         "--lr",
         "--mix",
         "--near-offset",
         "--samples",
         "--levels",
         "--features",
         "--base-resolution",
         "--level-scale",
         "--log2-table-size",
         "--hidden",
         "--hidden-layers",
         "--model",
         "--image-iterations",
         "--image-weight",
         "--image-lr",
         "--image-pixels",
         "--image-size",
         "--image-random-sizes"},
        {"--no-error-report", "--all-glyphs", "--skip-missing", "--no-embed-font", "--image-loss"});
    if (args.positional().size() != 1) Args::fail("noc bake: give exactly one FONT file");
    std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (out.empty()) Args::fail("noc bake: -o FILE.nocpack is required");
    const GlyphSetSpec spec = glyph_set_options(args);
    BakeOptions options;
    options.embed_font = !args.flag("--no-embed-font");
    options.training = training_options(args);
    options.group = static_cast<int>(args.get_int("--group", 0, 0, 1000000));
    options.measure_accuracy = !args.flag("--no-error-report");
    int face = static_cast<int>(args.get_int("--face", 0, 0, 65535));
    // The output is reserved before the font is read or anything trained.
    std::vector<std::string> inputs = {args.positional()[0]};
    if (args.has("--charset")) inputs.push_back(args.get("--charset"));
    PendingOutput pack_file(out, inputs);

    FontFace font(args.positional()[0], face);
    const GlyphSet set = select_glyphs(font, spec);
    if (!set.skipped.empty())
        std::printf("skipped %zu characters %s lacks: %s\n", set.skipped.size(),
                    font.stem().c_str(), codepoint_ranges(set.skipped).c_str());
    std::vector<PreparedGlyph> glyphs = prepare_glyphs(font, set.glyphs);
    options.model = model_options(args, glyphs);

    Runtime rt(args.get("--device"));
    const TrainSettings& ts = options.training;
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());
    std::printf("outline: %.0f texels long on average\n", mean_outline_length(glyphs));
    std::printf("model: %s\n", options.model.describe().c_str());
    std::printf("training %zu glyphs of %s: %d iterations, batch %d, seed %llu\n", glyphs.size(),
                font.stem().c_str(), ts.iterations, ts.batch,
                static_cast<unsigned long long>(ts.seed));
    std::fflush(stdout);

    ProgressReporter reporter(font.stem());
    BakeResult b = bake(rt, font, glyphs, options, std::ref(reporter));
    reporter.finish();
    write_nocpack(pack_file, b.pack);
    CacheBufferLayout layout(b.pack.config, static_cast<std::uint32_t>(b.pack.glyphs.size()));
    std::printf("wrote %s: %zu glyphs, %.1f MiB of parameters, trained in %s\n", out.c_str(),
                b.pack.glyphs.size(), double(layout.total_bytes()) / (1 << 20),
                format_duration(b.train_seconds).c_str());
    if (!b.accuracy.empty()) print_accuracy(font.stem().c_str(), merge_accuracy(b.accuracy));
    return 0;
}

} // namespace noc::cli

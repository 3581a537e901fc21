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
#include "noc/pipeline/bake.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/runtime/atomic_file.hpp"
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

// The model's capacity, per pack (stored in it; packs of one configuration render together).
ModelConfig model_options(const BakeArgs& a, double mean_outline) {
    if (a.model != "default") {
        for (const CLI::Option* f : a.capacity)
            if (given(f))
                fail("--model " + a.model + " chooses the model; leave out " + f->get_name());
        return a.model == "large" ? large_model() : choose_model(mean_outline);
    }
    ModelConfig m = a.config;
    try {
        m.validate();
    } catch (const Error& e) {
        fail(e.what());
    }
    return m;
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
    const std::string& out = a.out;
    const GlyphSetSpec spec = glyph_set_options(a);
    PackShard shard;
    if (!a.shard.empty()) shard = parse_pack_shard(a.shard);
    BakeOptions options;
    options.embed_font = !a.no_embed_font;
    options.training = training_options(a);
    options.group = parse_group(a.group);
    options.spread = a.spread;
    options.margin = a.margin;
    options.measure_accuracy = !a.no_error_report;
    // The output is reserved before the font is read or anything trained.
    std::vector<std::string> inputs = {a.font};
    if (given(a.charset_option)) inputs.push_back(a.charset);
    // OUT.partial too: a grouped bake writes its checkpoints there (and --resume reads it).
    check_output_set({{"-o", out}, {"-o's checkpoint", out + ".partial"}},
                     {{"FONT", a.font}, {"--charset", given(a.charset_option) ? a.charset : ""}});
    PendingOutput pack_file(out, inputs);

    FontFace font(a.font, a.face);
    const GlyphSet set = select_glyphs(font, spec);
    if (!set.skipped.empty())
        std::printf("skipped %zu characters %s lacks: %s\n", set.skipped.size(),
                    font.stem().c_str(), codepoint_ranges(set.skipped).c_str());
    // Every glyph checked and measured now; each is prepared again when its group trains.
    check_sdf_range(a.spread, a.margin);
    GlyphSurvey glyphs = survey_glyphs(font, set.glyphs, a.margin);
    // The model is chosen from the whole set, so every slice of a sharded bake agrees on it.
    options.model = model_options(a, glyphs.mean_outline_length());
    if (!a.shard.empty()) {
        GlyphSurvey slice =
            glyphs.subset(shard_positions(static_cast<std::uint32_t>(glyphs.size()), shard));
        if (slice.size() == 0)
            fail("--shard " + pack_shard_name(shard) + ": the set has only " +
                 std::to_string(glyphs.size()) + " glyphs; use at most that many shards");
        std::printf("slice %s of the set: %zu of %zu glyphs\n", pack_shard_name(shard).c_str(),
                    slice.size(), glyphs.size());
        glyphs = std::move(slice);
    }

    ProfiledRuntime rt(a.device);
    const TrainSettings& ts = options.training;
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());
    std::printf("outline: %.0f texels long on average\n", glyphs.mean_outline_length());
    std::printf("model: %s\n", options.model.describe().c_str());
    std::printf("training %zu glyphs of %s: %d iterations, batch %d, seed %llu\n", glyphs.size(),
                font.stem().c_str(), ts.iterations, ts.batch,
                static_cast<unsigned long long>(ts.seed));
    if (ts.image.iterations > 0)
        std::printf("then the image phase: %s\n", image_phase_note(ts.image).c_str());
    std::fflush(stdout);

    // With groups, the glyphs done so far after each one: a checksummed pack beside the output,
    // removed once the output is written (what --resume goes on from).
    const std::string partial_path = out + ".partial";
    NocPack partial;
    if (a.resume) {
        if (std::filesystem::exists(partial_path)) {
            partial = read_nocpack(partial_path);
            options.resume = &partial;
            std::printf("resuming from %s: %zu of %zu glyphs done, training the rest\n",
                        partial_path.c_str(), partial.glyphs.size(), glyphs.size());
        } else {
            std::printf("no %s to resume from: baking from the first glyph\n",
                        partial_path.c_str());
        }
    }
    options.group = bake_group_size(rt.info(), options, static_cast<std::uint32_t>(glyphs.size()));
    // With several groups, the finished models wait on disk beside the output (a scratch file
    // with no name, gone with the process), so memory does not grow with the glyphs.
    std::unique_ptr<ModelSpill> spill;
    ParamReader from_spill;
    if (options.group > 0 && static_cast<std::size_t>(options.group) < glyphs.size()) {
        spill = std::make_unique<ModelSpill>(out, options.model);
        options.spill = spill.get();
        from_spill = [&spill](std::size_t c, std::uint32_t first, std::uint32_t n, float* dst) {
            spill->read(c, first, n, dst);
        };
        const TrainingMemory m = training_memory(options.model, ts);
        std::printf("in groups of %d glyphs: %.1f MiB of training state each (%s)\n", options.group,
                    double(options.group) * double(m.device_bytes + m.host_bytes) / (1 << 20),
                    a.group == "auto" ? "chosen from the device's memory" : "--group");
        options.checkpoint = [&](const NocPack& pack, std::uint32_t done) {
            PendingOutput file(partial_path);
            write_nocpack_prefix(file, pack, done,
                                 {partial_note(done, static_cast<std::uint32_t>(glyphs.size()))},
                                 from_spill);
        };
    }
    std::fflush(stdout);
    ProgressReporter reporter(font.stem());
    BakeResult b = bake(rt, font, glyphs, options, std::ref(reporter));
    reporter.finish();
    if (!a.shard.empty()) b.pack.notes.push_back({kShardNote, pack_shard_name(shard)});
    b.pack.storage.precision = parse_param_precision(a.precision);
    b.pack.storage.compressed = a.compress;
    write_nocpack_prefix(pack_file, b.pack, static_cast<std::uint32_t>(b.pack.glyphs.size()), {},
                         from_spill);
    // The partial this bake wrote or went on from is done with; one it never touched (another
    // bake's, of other options) stays for that bake's --resume.
    if (spill || options.resume) {
        std::error_code ec;
        std::filesystem::remove(partial_path, ec);
    }
    spill.reset();
    CacheBufferLayout layout(b.pack.config, static_cast<std::uint32_t>(b.pack.glyphs.size()));
    std::printf("wrote %s: %zu glyphs, %.1f MiB of parameters (%s), trained in %s\n", out.c_str(),
                b.pack.glyphs.size(), double(layout.total_bytes()) / (1 << 20),
                param_storage_name(b.pack.storage).c_str(),
                format_duration(b.train_seconds).c_str());
    if (!b.accuracy.empty()) print_accuracy(font.stem().c_str(), merge_accuracy(b.accuracy));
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

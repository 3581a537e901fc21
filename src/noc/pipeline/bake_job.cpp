#include "noc/pipeline/bake_job.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace noc {

namespace {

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

std::string printed(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string printed(const char* format, ...) {
    char line[1024];
    va_list args;
    va_start(args, format);
    std::vsnprintf(line, sizeof line, format, args);
    va_end(args);
    return line;
}

} // namespace

ModelChoice parse_model_choice(const std::string& name) {
    if (name == "default") return ModelChoice::Given;
    if (name == "large") return ModelChoice::Large;
    if (name == "auto") return ModelChoice::Auto;
    throw Error(ErrorKind::InvalidArgument,
                "model '" + name + "' is not one of default, large, auto");
}

ModelConfig resolve_model(ModelChoice choice, const ModelConfig& given,
                          double mean_outline_length) {
    switch (choice) {
    case ModelChoice::Large:
        return large_model();
    case ModelChoice::Auto:
        return choose_model(mean_outline_length);
    case ModelChoice::Given:
        break;
    }
    given.validate();
    return given;
}

std::string bake_partial_path(const std::string& out) {
    return out + ".partial";
}

BakeJobResult bake_to_file(const BakeJob& job, const std::function<Runtime&()>& open_device,
                           const std::function<void(const std::string&)>& note,
                           const BakeProgressFn& progress) {
    auto say = [&](const std::string& line) {
        if (note) note(line);
    };
    BakeOptions options = job.options;
    options.training.validate();
    options.checkpoint = nullptr;
    options.resume = nullptr;
    options.spill = nullptr;
    check_sdf_range(options.spread, options.margin);
    const std::string& out = job.out;
    const std::string partial_path = bake_partial_path(out);
    // The output is reserved before the font is read or anything trained.
    std::vector<std::string> inputs = job.inputs;
    inputs.push_back(job.font);
    PendingOutput pack_file(out, inputs);

    FontFace font(job.font, job.face);
    const GlyphSet set = select_glyphs(font, job.glyphs);
    BakeJobResult result;
    result.skipped = set.skipped;
    if (!set.skipped.empty())
        say(printed("skipped %zu characters %s lacks: %s", set.skipped.size(), font.stem().c_str(),
                    codepoint_ranges(set.skipped).c_str()));
    // Every glyph checked and measured now; each is prepared again when its group trains.
    GlyphSurvey glyphs = survey_glyphs(font, set.glyphs, options.margin);
    // The model is chosen from the whole set, so every slice of a sharded bake agrees on it.
    options.model = resolve_model(job.model, options.model, glyphs.mean_outline_length());
    if (job.shard) {
        GlyphSurvey slice =
            glyphs.subset(shard_positions(static_cast<std::uint32_t>(glyphs.size()), *job.shard));
        if (slice.size() == 0)
            throw Error(ErrorKind::InvalidArgument, "shard " + pack_shard_name(*job.shard) +
                                                        ": the set has only " +
                                                        std::to_string(glyphs.size()) +
                                                        " glyphs; use at most that many shards");
        say(printed("slice %s of the set: %zu of %zu glyphs", pack_shard_name(*job.shard).c_str(),
                    slice.size(), glyphs.size()));
        glyphs = std::move(slice);
    }

    Runtime& rt = open_device();
    const TrainSettings& ts = options.training;
    say(printed("device: %s (%s)", rt.info().name.c_str(), rt.info().platform.c_str()));
    say(printed("outline: %.0f texels long on average", glyphs.mean_outline_length()));
    say("model: " + options.model.describe());
    say(printed("training %zu glyphs of %s: %d iterations, batch %d, seed %llu", glyphs.size(),
                font.stem().c_str(), ts.iterations, ts.batch,
                static_cast<unsigned long long>(ts.seed)));
    if (ts.image.iterations > 0) say("then the image phase: " + image_phase_note(ts.image));

    // With groups, the glyphs done so far after each one: a checksummed pack beside the output,
    // removed once the output is written (what a resumed job goes on from).
    NocPack partial;
    if (job.resume) {
        if (std::filesystem::exists(partial_path)) {
            partial = read_nocpack(partial_path);
            options.resume = &partial;
            say(printed("resuming from %s: %zu of %zu glyphs done, training the rest",
                        partial_path.c_str(), partial.glyphs.size(), glyphs.size()));
        } else {
            say("no " + partial_path + " to resume from: baking from the first glyph");
        }
    }
    const bool auto_group = options.group == kAutoGroup;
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
        say(printed("in groups of %d glyphs: %.1f MiB of training state each (%s)", options.group,
                    double(options.group) * double(m.device_bytes + m.host_bytes) / (1 << 20),
                    auto_group ? "chosen from the device's memory" : "the group size given"));
        const std::uint32_t total = static_cast<std::uint32_t>(glyphs.size());
        options.checkpoint = [&, total](const NocPack& pack, std::uint32_t done) {
            PendingOutput file(partial_path);
            write_nocpack_prefix(file, pack, done, {partial_note(done, total)}, from_spill);
        };
    }
    BakeResult b = bake(rt, font, glyphs, options, progress);
    if (job.shard) b.pack.notes.push_back({kShardNote, pack_shard_name(*job.shard)});
    b.pack.storage = job.storage;
    write_nocpack_prefix(pack_file, b.pack, static_cast<std::uint32_t>(b.pack.glyphs.size()), {},
                         from_spill);
    // The partial this bake wrote or went on from is done with; one it never touched (another
    // bake's, of other options) stays for that bake's resume.
    if (spill || options.resume) {
        std::error_code ec;
        std::filesystem::remove(partial_path, ec);
    }
    spill.reset();
    const CacheBufferLayout layout(b.pack.config, static_cast<std::uint32_t>(b.pack.glyphs.size()));
    result.glyphs = b.pack.glyphs.size();
    result.param_bytes = layout.total_bytes();
    result.accuracy = std::move(b.accuracy);
    result.train_seconds = b.train_seconds;
    result.model = b.pack.config;
    return result;
}

} // namespace noc

// The C API's bake: a font file's characters into a pack (noc::bake).
#include "noc/capi/capi_call.hpp"
#include "noc/capi/capi_handles.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/font_face.hpp"
#include "noc/font/glyph_ranges.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/pipeline/bake_job.hpp"
#include "noc/runtime/errors.hpp"

namespace {

// The C settings over the library's options; the library validates the training values.
noc::BakeOptions bake_options(const noc_bake_settings& s) {
    noc::BakeOptions o;
    o.training.iterations = s.iterations;
    o.training.batch = s.batch;
    o.training.lr = s.learning_rate;
    o.training.seed = s.seed;
    o.training.samples.near = s.near_samples;
    o.training.samples.band = s.band_samples;
    o.group = s.group;
    o.embed_font = s.embed_font != 0;
    o.measure_accuracy = false; // the C API returns no accuracy
    o.training.validate();
    return o;
}

// The library's progress as the C callback sees it.
noc_bake_progress c_progress(const noc::BakeProgress& b) {
    noc_bake_progress c{};
    c.glyphs = b.glyphs;
    c.groups = b.groups;
    c.group = b.group;
    c.group_first = b.first;
    c.group_last = b.last;
    c.glyphs_done = b.first;
    c.step = b.training.iteration;
    c.steps = b.training.iterations;
    c.loss = b.training.loss;
    c.fraction = b.fraction();
    c.elapsed_seconds = b.elapsed_s;
    c.estimated_seconds = b.estimate_s;
    return c;
}

noc::ModelChoice model_choice(int model) {
    switch (model) {
    case NOC_MODEL_DEFAULT:
        return noc::ModelChoice::Given;
    case NOC_MODEL_AUTO:
        return noc::ModelChoice::Auto;
    case NOC_MODEL_LARGE:
        return noc::ModelChoice::Large;
    default:
        break;
    }
    throw noc::Error(noc::ErrorKind::InvalidArgument, "model is not a noc_model_choice");
}

// The C settings checked and turned into the library's (the characters too).
struct CBake {
    noc::BakeOptions options;
    noc::ModelChoice model;
    std::vector<char32_t> chars;
    int face;
};
CBake c_bake(const char* chars, const noc_bake_settings* settings) {
    using noc::Error;
    using noc::ErrorKind;
    const std::string spec = noc::capi::string_arg(chars, "chars");
    const noc_bake_settings s = settings ? *settings : noc_bake_settings_default();
    if (s.face_index < 0 || s.face_index > 65535)
        throw Error(ErrorKind::InvalidArgument, "face index outside 0..65535");
    CBake b{bake_options(s), model_choice(s.model), noc::parse_char_set(spec), s.face_index};
    if (b.chars.empty()) throw Error(ErrorKind::InvalidArgument, "chars is empty");
    if (b.chars.size() > noc::kMaxBakeGlyphs)
        throw Error(ErrorKind::InvalidArgument,
                    "chars holds more than " + std::to_string(noc::kMaxBakeGlyphs) + " characters");
    return b;
}

// The C callback as the library's progress function (none for NULL); non-zero cancels.
noc::BakeProgressFn c_progress_fn(noc_bake_progress_fn progress, void* user) {
    if (!progress) return {};
    return [progress, user](const noc::BakeProgress& b) {
        const noc_bake_progress c = c_progress(b);
        if (progress(&c, user) != 0)
            throw noc::capi::Cancelled(
                "cancelled by the progress callback at step " + std::to_string(c.step) + " of " +
                std::to_string(c.steps) + " of glyphs " + std::to_string(c.group_first + 1) + ".." +
                std::to_string(c.group_last) + " of " + std::to_string(c.glyphs));
    };
}

} // namespace

extern "C" {

noc_bake_settings noc_bake_settings_default(void) {
    const noc::BakeOptions o;
    noc_bake_settings s{};
    s.iterations = o.training.iterations;
    s.batch = o.training.batch;
    s.learning_rate = o.training.lr;
    s.seed = o.training.seed;
    s.near_samples = o.training.samples.near;
    s.band_samples = o.training.samples.band;
    s.group = o.group;
    s.model = NOC_MODEL_DEFAULT;
    s.face_index = 0;
    s.embed_font = o.embed_font ? 1 : 0;
    return s;
}

noc_status noc_bake(noc_context* context, const char* font_path, const char* chars,
                    const noc_bake_settings* settings, noc_pack** out) {
    return noc_bake_with_progress(context, font_path, chars, settings, nullptr, nullptr, out);
}

noc_status noc_bake_with_progress(noc_context* context, const char* font_path, const char* chars,
                                  const noc_bake_settings* settings, noc_bake_progress_fn progress,
                                  void* user, noc_pack** out) {
    return noc::capi::guarded(progress ? "noc_bake_with_progress" : "noc_bake", [&] {
        noc::capi::require(out, "out");
        *out = nullptr;
        noc::capi::require(context, "context");
        const std::string path = noc::capi::string_arg(font_path, "font_path");
        CBake b = c_bake(chars, settings);
        noc::FontFace font(path, b.face);
        // Every glyph prepared (a missing one named) before any training.
        const std::vector<noc::PreparedGlyph> glyphs = noc::prepare_glyphs(font, b.chars);
        b.options.model =
            noc::resolve_model(b.model, b.options.model, noc::mean_outline_length(glyphs));
        noc::NocPack pack =
            noc::bake(context->runtime, font, glyphs, b.options, c_progress_fn(progress, user))
                .pack;
        *out = new noc_pack{std::move(pack), {}};
        return NOC_OK;
    });
}

noc_bake_file_options noc_bake_file_options_default(void) {
    noc_bake_file_options o{};
    return o;
}

noc_status noc_bake_to_file(noc_context* context, const char* font_path, const char* chars,
                            const noc_bake_settings* settings, const noc_bake_file_options* options,
                            const char* out_path, noc_bake_progress_fn progress, void* user) {
    return noc::capi::guarded("noc_bake_to_file", [&] {
        using noc::Error;
        using noc::ErrorKind;
        noc::capi::require(context, "context");
        const noc_bake_file_options o = options ? *options : noc_bake_file_options_default();
        CBake b = c_bake(chars, settings);
        noc::BakeJob job;
        job.font = noc::capi::string_arg(font_path, "font_path");
        job.out = noc::capi::string_arg(out_path, "out_path");
        job.face = b.face;
        job.glyphs.chars = std::move(b.chars);
        job.options = b.options;
        job.model = b.model;
        job.resume = o.resume != 0;
        if (o.shard_index != 0 || o.shard_count != 0) {
            if (o.shard_index < 1 || o.shard_index > o.shard_count ||
                o.shard_count > noc::kMaxShards)
                throw Error(ErrorKind::InvalidArgument,
                            "shard " + std::to_string(o.shard_index) + " of " +
                                std::to_string(o.shard_count) +
                                ": want 1 <= index <= count <= " + std::to_string(noc::kMaxShards));
            job.shard = noc::PackShard{o.shard_index, o.shard_count};
        }
        job.storage.precision = o.fp16 ? noc::ParamPrecision::Fp16 : noc::ParamPrecision::Fp32;
        job.storage.compressed = o.compress != 0;
        noc::bake_to_file(
            job, [&]() -> noc::Runtime& { return context->runtime; }, {},
            c_progress_fn(progress, user));
        return NOC_OK;
    });
}

} // extern "C"

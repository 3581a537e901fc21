// The C API's bake: a font file's characters into a pack (noc::bake).
#include "noc/capi/capi_call.hpp"
#include "noc/capi/capi_handles.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/font_face.hpp"
#include "noc/font/glyph_ranges.hpp"
#include "noc/pipeline/bake.hpp"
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
        using noc::Error;
        using noc::ErrorKind;
        noc::capi::require(out, "out");
        *out = nullptr;
        noc::capi::require(context, "context");
        const std::string path = noc::capi::string_arg(font_path, "font_path");
        const std::string spec = noc::capi::string_arg(chars, "chars");
        const noc_bake_settings s = settings ? *settings : noc_bake_settings_default();
        if (s.face_index < 0 || s.face_index > 65535)
            throw Error(ErrorKind::InvalidArgument, "face index outside 0..65535");
        if (s.model < NOC_MODEL_DEFAULT || s.model > NOC_MODEL_LARGE)
            throw Error(ErrorKind::InvalidArgument, "model is not a noc_model_choice");
        noc::BakeOptions options = bake_options(s);
        const std::vector<char32_t> codepoints = noc::parse_char_set(spec);
        if (codepoints.empty()) throw Error(ErrorKind::InvalidArgument, "chars is empty");
        if (codepoints.size() > noc::kMaxBakeGlyphs)
            throw Error(ErrorKind::InvalidArgument, "chars holds more than " +
                                                        std::to_string(noc::kMaxBakeGlyphs) +
                                                        " characters");
        noc::FontFace font(path, s.face_index);
        // Every glyph prepared (a missing one named) before any training.
        const std::vector<noc::PreparedGlyph> glyphs = noc::prepare_glyphs(font, codepoints);
        if (s.model == NOC_MODEL_AUTO) options.model = noc::choose_model(glyphs);
        if (s.model == NOC_MODEL_LARGE) options.model = noc::large_model();
        noc::BakeProgressFn report;
        if (progress)
            report = [progress, user](const noc::BakeProgress& b) {
                const noc_bake_progress c = c_progress(b);
                if (progress(&c, user) != 0)
                    throw noc::capi::Cancelled(
                        "cancelled by the progress callback at step " + std::to_string(c.step) +
                        " of " + std::to_string(c.steps) + " of glyphs " +
                        std::to_string(c.group_first + 1) + ".." + std::to_string(c.group_last) +
                        " of " + std::to_string(c.glyphs));
            };
        noc::NocPack pack = noc::bake(context->runtime, font, glyphs, options, report).pack;
        *out = new noc_pack{std::move(pack), {}};
        return NOC_OK;
    });
}

} // extern "C"

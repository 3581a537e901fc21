#include "noc/pipeline/bake.hpp"

#include "noc/font/sha256.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>

namespace noc {

namespace {
// Mean visible outline, in texels of the 64 grid, past which --model auto takes the large model.
constexpr double kLargeModelOutline = 400; // Latin faces: 204-286; CJK: 311-692
} // namespace

PackGlyph pack_glyph(const PreparedGlyph& g) {
    PackGlyph pg;
    pg.codepoint = g.outline.codepoint != 0 ? g.outline.codepoint : kNoCodepoint;
    pg.glyph_index = g.outline.glyph_index;
    pg.fit_scale = g.fit.scale;
    pg.fit_offset_x = g.fit.offset.x;
    pg.fit_offset_y = g.fit.offset.y;
    pg.advance = g.outline.metrics.advance;
    pg.bearing_x = g.outline.metrics.bearing_x;
    pg.bearing_y = g.outline.metrics.bearing_y;
    pg.width = g.outline.metrics.width;
    pg.height = g.outline.metrics.height;
    return pg;
}

std::vector<PreparedGlyph> prepare_glyphs(const FontFace& font, const std::vector<char32_t>& chars,
                                          int size, double margin) {
    std::vector<PreparedGlyph> glyphs;
    glyphs.reserve(chars.size());
    for (char32_t c : chars)
        glyphs.push_back(prepare_glyph(font, c, size, margin));
    return glyphs;
}

std::vector<PreparedGlyph> prepare_glyphs(const FontFace& font, const std::vector<GlyphRef>& refs,
                                          int size, double margin) {
    std::vector<PreparedGlyph> glyphs;
    glyphs.reserve(refs.size());
    for (const GlyphRef& r : refs)
        glyphs.push_back(prepare_glyph_index(font, r.glyph_index, r.codepoint, size, margin));
    return glyphs;
}

PackFontIdentity pack_font_identity(const FontFace& font) {
    PackFontIdentity id;
    id.style = font.style();
    id.postscript_name = font.postscript_name();
    id.face_index = static_cast<std::uint32_t>(font.face_index());
    const FaceLineMetrics m = font.line_metrics();
    id.ascender = m.ascender;
    id.descender = m.descender;
    id.line_gap = m.line_gap;
    id.line_height = m.line_height;
    id.underline_position = m.underline_position;
    id.underline_thickness = m.underline_thickness;
    id.file_size = font.bytes().size();
    const Sha256 digest = sha256(font.bytes().data(), font.bytes().size());
    std::copy(digest.begin(), digest.end(), id.sha256.begin());
    return id;
}

std::uint32_t bake_key(const PreparedGlyph& glyph) {
    // A glyph without a code point is keyed past U+10FFFF by its glyph index.
    const GlyphOutline& o = glyph.outline;
    return o.codepoint != 0 ? o.codepoint : 0x110000u + o.glyph_index;
}

BakeResult bake(Runtime& rt, const FontFace& font, const std::vector<char32_t>& chars,
                const BakeOptions& options, const BakeProgressFn& progress) {
    return bake(rt, font, prepare_glyphs(font, chars), options, progress);
}

ModelConfig large_model() {
    ModelConfig c;
    c.levels = 8;
    c.log2_table_size = 15;
    return c;
}

double mean_outline_length(const std::vector<PreparedGlyph>& glyphs) {
    double sum = 0;
    for (const PreparedGlyph& g : glyphs)
        sum += g.shape.visible_length();
    return glyphs.empty() ? 0 : sum / double(glyphs.size());
}

ModelConfig choose_model(const std::vector<PreparedGlyph>& glyphs) {
    return mean_outline_length(glyphs) > kLargeModelOutline ? large_model() : ModelConfig{};
}

double train_in_groups(Trainer& trainer, const ModelConfig& config,
                       const std::vector<PreparedGlyph>& glyphs, int group, int size, double spread,
                       const std::vector<float>* initial, std::vector<float>& params,
                       const BakeProgressFn& progress, const GroupDoneFn& done) {
    if (group < 0) throw Error(ErrorKind::InvalidArgument, "negative group size");
    const std::uint32_t N = static_cast<std::uint32_t>(glyphs.size());
    const CacheBufferLayout layout(config, N);
    const std::uint32_t step = group > 0 ? static_cast<std::uint32_t>(group) : N;
    double seconds = 0;
    for (std::uint32_t first = 0; first < N; first += step) {
        const std::uint32_t last = std::min(N, first + step);
        std::vector<const PreparedShape*> shapes;
        std::vector<std::uint32_t> keys;
        const CacheBufferLayout group_layout(config, last - first);
        std::vector<float> start;
        if (initial) start.assign(group_layout.total_floats(), 0.0f);
        for (std::uint32_t g = first; g < last; ++g) {
            shapes.push_back(&glyphs[g].shape);
            keys.push_back(bake_key(glyphs[g]));
            if (initial)
                group_layout.scatter_model(g - first, layout.gather_model(g, *initial), start);
        }
        auto report = [&](const TrainProgress& p) {
            if (progress) progress({first, last, N, p});
        };
        TrainResult r =
            trainer.train(shapes, keys, size, spread, report, initial ? &start : nullptr);
        seconds += r.seconds;
        for (std::uint32_t g = first; g < last; ++g)
            layout.scatter_model(g, r.layout.gather_model(g - first, r.params), params);
        if (done) done(r, shapes);
    }
    return seconds;
}

BakeResult bake(Runtime& rt, const FontFace& font, const std::vector<PreparedGlyph>& glyphs,
                const BakeOptions& options, const BakeProgressFn& progress) {
    if (options.group < 0) throw Error(ErrorKind::InvalidArgument, "bake: negative group size");
    const ModelConfig& config = options.model;
    const TrainSettings& ts = options.training;
    Trainer trainer(rt, config, ts); // validates both before any work
    BakeResult b;
    NocPack& pack = b.pack;
    const std::uint32_t N = static_cast<std::uint32_t>(glyphs.size());
    CacheBufferLayout layout(config, N);
    pack.config = config;
    pack.font_name = font.stem();
    pack.font_family = font.family();
    pack.units_per_em = font.units_per_em();
    pack.has_font_identity = true;
    pack.font = pack_font_identity(font);
    if (options.embed_font) pack.font_file = font.bytes();
    pack.texture_size = kDefaultTextureSize;
    pack.margin = kDefaultMargin;
    pack.spread = kDefaultSpread;
    pack.has_training = true;
    pack.training = ts;
    pack.params.assign(layout.total_floats(), 0.0f);
    for (const PreparedGlyph& g : glyphs)
        pack.glyphs.push_back(pack_glyph(g));

    b.train_seconds = train_in_groups(
        trainer, config, glyphs, options.group, kDefaultTextureSize, kDefaultSpread, nullptr,
        pack.params, progress,
        [&](const TrainResult& r, const std::vector<const PreparedShape*>& shapes) {
            for (const SdfGrid& grid : r.exact)
                pack.masks.insert(pack.masks.end(), grid.mask.begin(), grid.mask.end());
            if (options.measure_accuracy) {
                std::vector<ModelAccuracy> acc =
                    measure_model_accuracy(rt, r.layout, r.params, shapes, r.exact, kDefaultSpread);
                b.accuracy.insert(b.accuracy.end(), acc.begin(), acc.end());
            }
        });
    // Nothing that changes from run to run (the training time is the BakeResult's): a bake
    // repeats byte for byte on a device, and the parts of a sharded bake merge into it.
    pack.notes = {{"device", rt.info().name}};
    if (ts.image.iterations > 0) pack.notes.push_back({"image_phase", image_phase_note(ts.image)});
    return b;
}

} // namespace noc

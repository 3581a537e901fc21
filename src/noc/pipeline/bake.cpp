#include "noc/pipeline/bake.hpp"

#include "noc/pack/pack_shards.hpp"

#include "noc/font/sha256.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/host_memory.hpp"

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
    check_sdf_range(options.spread, options.margin);
    return bake(rt, font, prepare_glyphs(font, chars, kDefaultTextureSize, options.margin), options,
                progress);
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

ModelConfig choose_model(double mean_outline_length) {
    return mean_outline_length > kLargeModelOutline ? large_model() : ModelConfig{};
}

ModelConfig choose_model(const std::vector<PreparedGlyph>& glyphs) {
    return choose_model(mean_outline_length(glyphs));
}

double GlyphSurvey::mean_outline_length() const {
    double sum = 0;
    for (double l : outline_lengths)
        sum += l;
    return outline_lengths.empty() ? 0 : sum / double(outline_lengths.size());
}

GlyphSurvey GlyphSurvey::subset(const std::vector<std::uint32_t>& positions) const {
    GlyphSurvey s;
    for (std::uint32_t i : positions) {
        s.refs.push_back(refs.at(i));
        s.records.push_back(records.at(i));
        s.outline_lengths.push_back(outline_lengths.at(i));
    }
    return s;
}

void check_sdf_range(double spread, double margin) {
    if (!(spread >= 1 && spread <= 24))
        throw Error(ErrorKind::InvalidArgument, "bake: the spread must be in [1, 24] texels");
    if (!(margin >= 0 && margin <= 24))
        throw Error(ErrorKind::InvalidArgument, "bake: the margin must be in [0, 24] texels");
}

GlyphSurvey survey_glyphs(const FontFace& font, const std::vector<GlyphRef>& glyphs,
                          double margin) {
    GlyphSurvey s;
    s.refs = glyphs;
    s.records.reserve(glyphs.size());
    s.outline_lengths.reserve(glyphs.size());
    for (const GlyphRef& r : glyphs) {
        const PreparedGlyph g =
            prepare_glyph_index(font, r.glyph_index, r.codepoint, kDefaultTextureSize, margin);
        s.records.push_back(pack_glyph(g));
        s.outline_lengths.push_back(g.shape.visible_length());
    }
    return s;
}

double BakeProgress::fraction() const {
    const double steps = double(glyphs - start) * training.iterations;
    if (steps <= 0) return 1;
    return std::min(1.0, (double(first - start) * training.iterations +
                          double(last - first) * training.iteration) /
                             steps);
}

BakeEstimate::BakeEstimate(std::uint32_t glyphs, std::uint32_t start, std::uint32_t group_size)
    : glyphs_(glyphs), start_(start), group_size_(std::max<std::uint32_t>(1, group_size)) {}

void BakeEstimate::step(std::uint32_t first, const TrainProgress& p) {
    step(first, p, clock_.elapsed());
}

void BakeEstimate::step(std::uint32_t first, const TrainProgress& p, double now) {
    elapsed_ = now;
    if (p.iteration <= 0 || p.iterations <= 0) return;
    const std::uint32_t last = std::min(glyphs_, first + group_size_);
    // The pace of the steps after the group's first report (its first step, a warm-up that pays
    // for first launches) once there are any, else that of the steps so far.
    if (warm_step_ == 0 || p.iteration <= warm_step_) {
        warm_step_ = p.iteration;
        warm_s_ = p.elapsed_s;
    }
    const int paced = p.iteration > warm_step_ ? p.iteration - warm_step_ : p.iteration;
    const double per_step =
        (p.iteration > warm_step_ ? p.elapsed_s - warm_s_ : p.elapsed_s) / paced;
    pace_steps_ = paced;
    const double left_here = per_step * (p.iterations - p.iteration);
    // A glyph's share of a whole group: of the groups done when there are any (their setup,
    // steps and whatever follows them, as measured), else of this one (its setup, before its
    // first step, and its steps at this pace).
    const double here_s = (now - group_began_) + left_here;
    const double per_glyph =
        done_glyphs_ > 0 ? done_seconds_ / done_glyphs_ : here_s / double(last - first);
    estimate_ = now + left_here + per_glyph * double(glyphs_ - last);
}

void BakeEstimate::group_done(std::uint32_t last) {
    group_done(last, clock_.elapsed());
}

void BakeEstimate::group_done(std::uint32_t last, double now) {
    done_seconds_ = now;
    done_glyphs_ = last - start_;
    warm_step_ = 0;
    group_began_ = now;
    elapsed_ = now;
}

void BakeEstimate::fill(BakeProgress& p) const {
    const std::uint32_t todo = glyphs_ - std::min(glyphs_, start_);
    p.groups = (todo + group_size_ - 1) / group_size_;
    p.group = (std::max(p.first, start_) - start_) / group_size_;
    p.group_size = std::min(group_size_, glyphs_);
    p.start = start_;
    p.elapsed_s = elapsed_;
    p.estimate_s = estimate_;
    p.pace_steps = pace_steps_;
}

namespace {
// Groups handed out from glyphs prepared already (copies of one group at a time).
PrepareGroupFn groups_of(const std::vector<PreparedGlyph>& glyphs) {
    return [&glyphs](std::uint32_t first, std::uint32_t last) {
        return std::vector<PreparedGlyph>(glyphs.begin() + first, glyphs.begin() + last);
    };
}
} // namespace

double train_in_groups(Trainer& trainer, const ModelConfig& config,
                       const std::vector<PreparedGlyph>& glyphs, int group, int size, double spread,
                       const std::vector<float>* initial, std::vector<float>& params,
                       const BakeProgressFn& progress, const GroupDoneFn& done,
                       std::uint32_t start) {
    return train_in_groups(trainer, config, static_cast<std::uint32_t>(glyphs.size()),
                           groups_of(glyphs), group, size, spread, initial, params, progress, done,
                           start);
}

double train_in_groups(Trainer& trainer, const ModelConfig& config, std::uint32_t N,
                       const PrepareGroupFn& prepare, int group, int size, double spread,
                       const std::vector<float>* initial, std::vector<float>& params,
                       const BakeProgressFn& progress, const GroupDoneFn& done,
                       std::uint32_t start) {
    if (group < 0) throw Error(ErrorKind::InvalidArgument, "negative group size");
    const CacheBufferLayout layout(config, N);
    if (!params.empty() && params.size() != layout.total_floats())
        throw Error(ErrorKind::InvalidArgument,
                    "train_in_groups: params of " + std::to_string(params.size()) +
                        " floats for a layout of " + std::to_string(layout.total_floats()));
    const std::uint32_t step = group > 0 ? static_cast<std::uint32_t>(group) : N;
    if (start > N || (start < N && step > 0 && start % step != 0))
        throw Error(ErrorKind::InvalidArgument, "train_in_groups: glyph " + std::to_string(start) +
                                                    " does not start a group of " +
                                                    std::to_string(step));
    double seconds = 0;
    BakeEstimate estimate(N, start, step);
    BakeProgress plan{start, std::min(N, start + step), N, {}};
    estimate.fill(plan);
    plan.training.iterations = trainer.iterations();
    if (progress && start < N) progress(plan);
    for (std::uint32_t first = start; first < N; first += step) {
        const std::uint32_t last = std::min(N, first + step);
        const std::string span = "glyphs " + std::to_string(first) + ".." + std::to_string(last) +
                                 " of " + std::to_string(N);
        Activity preparing("preparing the training samples of " + span);
        const std::vector<PreparedGlyph> glyphs = prepare(first, last);
        if (glyphs.size() != last - first)
            throw Error(ErrorKind::InvalidArgument, "train_in_groups: the group of glyphs " +
                                                        std::to_string(first) + ".." +
                                                        std::to_string(last) + " came back short");
        std::vector<const PreparedShape*> shapes;
        std::vector<std::uint32_t> keys;
        const CacheBufferLayout group_layout(config, last - first);
        std::vector<float> from;
        if (initial) from.assign(group_layout.total_floats(), 0.0f);
        for (std::uint32_t g = first; g < last; ++g) {
            shapes.push_back(&glyphs[g - first].shape);
            keys.push_back(bake_key(glyphs[g - first]));
            if (initial)
                group_layout.scatter_model(g - first, layout.gather_model(g, *initial), from);
        }
        auto report = [&](const TrainProgress& p) {
            if (!progress) return;
            BakeProgress b{first, last, N, p};
            estimate.step(first, p);
            estimate.fill(b);
            progress(b);
        };
        Activity training("training " + span);
        TrainResult r =
            trainer.train(shapes, keys, size, spread, report, initial ? &from : nullptr);
        seconds += r.seconds;
        for (std::uint32_t g = first; !params.empty() && g < last; ++g)
            layout.scatter_model(g, r.layout.gather_model(g - first, r.params), params);
        if (done) done(r, shapes);
        estimate.group_done(last);
    }
    return seconds;
}

std::pair<std::string, std::string> partial_note(std::uint32_t done, std::uint32_t glyphs) {
    return {kPartialNote, std::to_string(done) + "/" + std::to_string(glyphs)};
}

NocPack partial_pack(const NocPack& pack, std::uint32_t done) {
    const std::uint32_t N = static_cast<std::uint32_t>(pack.glyphs.size());
    if (done > N)
        throw Error(ErrorKind::InvalidArgument, "partial_pack: more glyphs than the pack");
    NocPack p = pack;
    const std::size_t S2 = std::size_t(pack.texture_size) * pack.texture_size;
    p.glyphs.resize(done);
    p.masks.resize(std::min(p.masks.size(), std::size_t(done) * S2));
    const CacheBufferLayout whole(pack.config, N), part(pack.config, done);
    p.params.assign(part.total_floats(), 0.0f);
    for (std::uint32_t g = 0; g < done; ++g)
        part.scatter_model(g, whole.gather_model(g, pack.params), p.params);
    p.notes.push_back(partial_note(done, N));
    return p;
}

namespace {

// How many glyphs of the bake `pack` is (fields filled, no models yet) a resumable partial holds:
// refused unless it is this bake's, cut at one of its group boundaries.
std::uint32_t resume_point(const NocPack& partial, const NocPack& pack, std::uint32_t group) {
    auto bad = [](const std::string& what) {
        throw Error(ErrorKind::InvalidArgument, "cannot resume: the partial bake " + what);
    };
    bool noted = false;
    for (const auto& kv : partial.notes)
        noted = noted || kv.first == kPartialNote;
    if (!noted) bad("has no 'partial' note");
    const std::string diff = pack_header_difference(partial, pack, {kPartialNote});
    if (!diff.empty()) bad("is another bake's: " + diff);
    const std::uint32_t M = static_cast<std::uint32_t>(partial.glyphs.size()),
                        N = static_cast<std::uint32_t>(pack.glyphs.size());
    if (M == 0 || M >= N || (group > 0 && M % group != 0))
        bad("holds " + std::to_string(M) + " glyphs, not whole groups of " + std::to_string(group) +
            " of this bake's " + std::to_string(N));
    for (std::uint32_t g = 0; g < M; ++g) {
        const PackGlyph &a = partial.glyphs[g], &b = pack.glyphs[g];
        if (a.codepoint != b.codepoint || a.glyph_index != b.glyph_index ||
            a.fit_scale != b.fit_scale)
            bad("has another glyph at position " + std::to_string(g + 1));
    }
    return M;
}

} // namespace

int bake_group_size(const DeviceInfo& device, const BakeOptions& options, std::uint32_t glyphs) {
    if (options.group == kAutoGroup)
        return static_cast<int>(
            auto_group_size(device, options.model, options.training, glyphs, kDefaultTextureSize));
    if (options.group < 0) throw Error(ErrorKind::InvalidArgument, "bake: negative group size");
    return options.group;
}

namespace {

// A bake of the glyphs with these pack entries, prepared a group at a time by `prepare`.
BakeResult bake_glyphs(Runtime& rt, const FontFace& font, const std::vector<PackGlyph>& records,
                       const PrepareGroupFn& prepare, const BakeOptions& options,
                       const BakeProgressFn& progress) {
    check_sdf_range(options.spread, options.margin);
    const int group =
        bake_group_size(rt.info(), options, static_cast<std::uint32_t>(records.size()));
    const ModelConfig& config = options.model;
    const TrainSettings& ts = options.training;
    Trainer trainer(rt, config, ts); // validates both before any work
    // A group that cannot fit is refused now, saying how much it needs, not as an allocation
    // failure after minutes of preparing samples.
    check_group_memory(rt.info(), config, ts,
                       group > 0
                           ? std::min<std::uint32_t>(static_cast<std::uint32_t>(group),
                                                     static_cast<std::uint32_t>(records.size()))
                           : static_cast<std::uint32_t>(records.size()),
                       physical_memory_bytes(), kDefaultTextureSize);
    Activity activity("allocating the pack of " + std::to_string(records.size()) + " glyphs");
    BakeResult b;
    NocPack& pack = b.pack;
    const std::uint32_t N = static_cast<std::uint32_t>(records.size());
    CacheBufferLayout layout(config, N);
    pack.config = config;
    pack.font_name = font.stem();
    pack.font_family = font.family();
    pack.units_per_em = font.units_per_em();
    pack.has_font_identity = true;
    pack.font = pack_font_identity(font);
    if (options.embed_font) pack.font_file = font.bytes();
    pack.texture_size = kDefaultTextureSize;
    pack.margin = options.margin;
    pack.spread = options.spread;
    pack.has_training = true;
    pack.training = ts;
    if (options.spill && options.spill->models() != 0)
        throw Error(ErrorKind::InvalidArgument, "bake: the model spill holds models already");
    // Without a spill, the models are scattered into the pack's buffer as groups finish.
    if (!options.spill) pack.params.assign(layout.total_floats(), 0.0f);
    // Filled group by group: reserved, so growing it never holds two copies.
    pack.masks.reserve(std::size_t(N) * kDefaultTextureSize * kDefaultTextureSize);
    pack.glyphs = records;
    // Nothing that changes from run to run (the training time is the BakeResult's): a bake
    // repeats byte for byte on a device, and the parts of a sharded bake merge into it.
    pack.notes = {{"device", rt.info().name}};
    if (ts.image.iterations > 0) pack.notes.push_back({"image_phase", image_phase_note(ts.image)});
    std::uint32_t start = 0;
    if (options.resume) {
        const NocPack& r = *options.resume;
        // The partial's storage is the one it was written with; the resumed bake keeps ours.
        NocPack mine = pack;
        mine.storage = r.storage;
        start = resume_point(r, mine, static_cast<std::uint32_t>(group));
        pack.masks = r.masks;
        const CacheBufferLayout part(config, start);
        if (options.spill)
            options.spill->append(part, r.params);
        else
            for (std::uint32_t g = 0; g < start; ++g)
                layout.scatter_model(g, part.gather_model(g, r.params), pack.params);
    }

    b.train_seconds = train_in_groups(
        trainer, config, N, prepare, group, kDefaultTextureSize, options.spread, nullptr,
        pack.params, progress,
        [&](const TrainResult& r, const std::vector<const PreparedShape*>& shapes) {
            if (options.spill) options.spill->append(r.layout, r.params);
            for (const SdfGrid& grid : r.exact)
                pack.masks.insert(pack.masks.end(), grid.mask.begin(), grid.mask.end());
            if (options.measure_accuracy) {
                std::vector<ModelAccuracy> acc =
                    measure_model_accuracy(rt, r.layout, r.params, shapes, r.exact, options.spread);
                b.accuracy.insert(b.accuracy.end(), acc.begin(), acc.end());
            }
            const std::uint32_t done = static_cast<std::uint32_t>(
                pack.masks.size() / (std::size_t(kDefaultTextureSize) * kDefaultTextureSize));
            if (options.checkpoint && done < N) options.checkpoint(pack, done);
        },
        start);
    return b;
}

} // namespace

BakeResult bake(Runtime& rt, const FontFace& font, const std::vector<PreparedGlyph>& glyphs,
                const BakeOptions& options, const BakeProgressFn& progress) {
    std::vector<PackGlyph> records;
    records.reserve(glyphs.size());
    for (const PreparedGlyph& g : glyphs) {
        if (g.fit.margin != options.margin)
            throw Error(ErrorKind::InvalidArgument,
                        "bake: glyph " + std::to_string(g.outline.glyph_index) +
                            " was prepared with a margin of " + std::to_string(g.fit.margin) +
                            " texels, the bake's is " + std::to_string(options.margin));
        records.push_back(pack_glyph(g));
    }
    return bake_glyphs(rt, font, records, groups_of(glyphs), options, progress);
}

BakeResult bake(Runtime& rt, const FontFace& font, const GlyphSurvey& glyphs,
                const BakeOptions& options, const BakeProgressFn& progress) {
    if (glyphs.records.size() != glyphs.size() || glyphs.outline_lengths.size() != glyphs.size())
        throw Error(ErrorKind::InvalidArgument, "bake: a glyph survey with uneven lists");
    return bake_glyphs(
        rt, font, glyphs.records,
        [&](std::uint32_t first, std::uint32_t last) {
            std::vector<PreparedGlyph> group;
            group.reserve(last - first);
            for (std::uint32_t i = first; i < last; ++i) {
                const GlyphRef& r = glyphs.refs[i];
                group.push_back(prepare_glyph_index(font, r.glyph_index, r.codepoint,
                                                    kDefaultTextureSize, options.margin));
                // The outline must be the one surveyed (its fit is in the pack already).
                const PackGlyph& want = glyphs.records[i];
                const PackGlyph got = pack_glyph(group.back());
                if (got.fit_scale != want.fit_scale || got.fit_offset_x != want.fit_offset_x ||
                    got.fit_offset_y != want.fit_offset_y || got.glyph_index != want.glyph_index)
                    throw Error(ErrorKind::InvalidArgument, font.path() + ": glyph " +
                                                                std::to_string(r.glyph_index) +
                                                                " is not the one surveyed");
            }
            return group;
        },
        options, progress);
}

} // namespace noc

#pragma once
// Baking a font into a pack: the glyphs' outlines prepared, one NOC per glyph trained (in
// groups of `group` glyphs, or all at once), their masks and parameters gathered into a
// NocPack with the font's metrics and the training settings, and optionally each model's
// measured accuracy. What `noc bake` runs; a consumer calls it the same way.
#include "noc/eval/model_accuracy.hpp"
#include "noc/export/noc_api_export.h"
#include "noc/font/glyph_set.hpp"
#include "noc/font/prepared_glyph.hpp"
#include "noc/model/trainer.hpp"
#include "noc/model/training_loop.hpp"
#include "noc/model/training_memory.hpp"
#include "noc/pack/model_spill.hpp"
#include "noc/pack/nocpack.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace noc {

// BakeOptions::group: the group size chosen from the device's memory (auto_group_size).
constexpr int kAutoGroup = -1;

struct NOC_API_EXPORT BakeOptions {
    ModelConfig model;
    TrainSettings training;
    // Glyphs trained per launch set, streamed through one set of training buffers: 0 = all at
    // once, kAutoGroup = as many as a quarter of the device's memory holds (model/
    // training_memory.hpp). The models do not depend on it.
    int group = kAutoGroup;
    // The SDF's spread r and the glyph fit's margin, in texels of the 64×64 grid: a wider range
    // gives effects (style graphs' glows, outlines, shadows) room, at the cost of the texels'
    // resolution near the edge. Glyphs handed in prepared must have this margin.
    double spread = kDefaultSpread;
    double margin = kDefaultMargin;
    bool measure_accuracy = true; // fill BakeResult::accuracy
    bool embed_font = true;       // the font file's bytes go into the pack (its identity always)
    // A resumable bake: after every group but the last, `checkpoint` gets the pack being baked
    // and how many of its glyphs are done (their masks and models in place): partial_pack(pack,
    // done) is the valid pack with a "partial" note they make, and write_nocpack_prefix with
    // partial_note(done, N) writes it without a copy. Given such a pack as `resume`, the bake takes
    // those glyphs from it and trains on from the next group; the result is the uninterrupted
    // bake's (each glyph trains alone). `resume` must come from a bake of the same font, glyphs,
    // group size and options: InvalidArgument otherwise.
    std::function<void(const NocPack& pack, std::uint32_t done)> checkpoint;
    const NocPack* resume = nullptr;
    // Where the finished groups' models go as each group completes, instead of staying in memory
    // (pack/model_spill.hpp; empty when the bake starts): the bake's memory then does not grow
    // with its glyphs, and BakeResult::pack.params (and the checkpoint's pack's) stay empty —
    // write them with write_nocpack_prefix and the spill's read().
    ModelSpill* spill = nullptr;
};

// The note a partial pack carries: "partial" = "M/N" (M of the N glyphs done).
constexpr const char* kPartialNote = "partial";
NOC_API_EXPORT std::pair<std::string, std::string> partial_note(std::uint32_t done,
                                                                std::uint32_t glyphs);

// Where a bake is: the group of glyphs [first, last) of `glyphs`, and its training progress.
// The first report comes before any work, with training.iteration 0: the plan (glyphs, groups,
// steps) and no estimate yet. Then each group's reports (TrainSettings::report_every and
// report_seconds: the first after the group's first step), each with an estimate of the whole
// bake from the pace measured so far: the first group's from its setup (the training samples)
// and its steps (after the first, a warm-up, once there are more), extrapolated by glyphs; later
// ones from the groups done.
struct NOC_API_EXPORT BakeProgress {
    std::uint32_t first = 0, last = 0, glyphs = 0;
    TrainProgress training;
    std::uint32_t group = 0, groups = 0; // this group's index among the groups, and their count
    std::uint32_t group_size = 0;        // glyphs per group (the last may have fewer)
    std::uint32_t start = 0;             // glyphs done before this bake began (a resumed bake)
    double elapsed_s = 0;                // since the bake's first group began (setup included)
    double estimate_s = 0;               // the whole bake's estimated seconds; 0: none yet
    int pace_steps = 0; // the steps of this group its pace is measured over (after the first)
    // The estimate's seconds still to go (0 without an estimate).
    double remaining_s() const { return estimate_s > elapsed_s ? estimate_s - elapsed_s : 0; }
    // Of the steps of the glyphs this bake trains (after `start`), the fraction done: 0 .. 1.
    double fraction() const;
};
using BakeProgressFn = std::function<void(const BakeProgress&)>;

// The bookkeeping behind BakeProgress's plan fields and estimate (what train_in_groups fills in):
// a clock started with the bake, fed each group's training reports and ends. The overloads with
// `now` take the clock's reading from the caller (tests).
class NOC_API_EXPORT BakeEstimate {
  public:
    BakeEstimate(std::uint32_t glyphs, std::uint32_t start, std::uint32_t group_size);
    void step(std::uint32_t first, const TrainProgress& p);
    void step(std::uint32_t first, const TrainProgress& p, double now);
    void group_done(std::uint32_t last);
    void group_done(std::uint32_t last, double now);
    // Sets p's group, groups, group_size, start, elapsed_s and estimate_s (from p.first).
    void fill(BakeProgress& p) const;

  private:
    std::uint32_t glyphs_, start_, group_size_;
    TrainingClock clock_;
    double elapsed_ = 0, estimate_ = 0;
    double group_began_ = 0, done_seconds_ = 0;
    std::uint32_t done_glyphs_ = 0;
    int warm_step_ = 0, pace_steps_ = 0;
    double warm_s_ = 0;
};

struct NOC_API_EXPORT BakeResult {
    NocPack pack;
    std::vector<ModelAccuracy> accuracy; // per glyph (empty unless measured)
    double train_seconds = 0;
};

// A prepared glyph's entry in a pack: codepoint (kNoCodepoint for none), glyph index, fit and
// metrics.
NOC_API_EXPORT PackGlyph pack_glyph(const PreparedGlyph& glyph);
// The font's identity as a pack records it: style, names, face, line metrics, size, SHA-256.
NOC_API_EXPORT PackFontIdentity pack_font_identity(const FontFace& font);

// The key that seeds a glyph's training (with the settings' seed): its code point, or for a
// glyph without one U+10FFFF + 1 + its glyph index.
NOC_API_EXPORT std::uint32_t bake_key(const PreparedGlyph& glyph);

// The glyphs of `chars` prepared for training; throws MissingGlyph (naming the character)
// before any work when the font lacks one.
NOC_API_EXPORT std::vector<PreparedGlyph> prepare_glyphs(const FontFace& font,
                                                         const std::vector<char32_t>& chars,
                                                         int size = kDefaultTextureSize,
                                                         double margin = kDefaultMargin);
// The glyphs of a glyph set (font/glyph_set.hpp), by glyph index.
NOC_API_EXPORT std::vector<PreparedGlyph> prepare_glyphs(const FontFace& font,
                                                         const std::vector<GlyphRef>& glyphs,
                                                         int size = kDefaultTextureSize,
                                                         double margin = kDefaultMargin);

// The model a set of glyphs needs (`noc bake --model auto`): the default configuration, or a
// larger one (8 grid levels to 273 cells, a 2^15 table: about 11× the bytes per glyph) when the
// glyphs' visible outlines are long — CJK ideographs, shaded display faces. Measured in
// docs/measurements.md ("Model capacity").
NOC_API_EXPORT ModelConfig large_model();
NOC_API_EXPORT double
mean_outline_length(const std::vector<PreparedGlyph>& glyphs); // texels of the 64 grid
NOC_API_EXPORT ModelConfig choose_model(const std::vector<PreparedGlyph>& glyphs);

// A bake's glyphs without their prepared outlines: what a bake of many glyphs knows up front
// (each glyph prepared once to check it, record its pack entry and measure its outline, then
// dropped) and prepares again, a group at a time, when the group trains.
struct NOC_API_EXPORT GlyphSurvey {
    std::vector<GlyphRef> refs;          // glyph index and code point (0 for none)
    std::vector<PackGlyph> records;      // pack_glyph of each
    std::vector<double> outline_lengths; // visible outline, texels of the 64 grid
    std::size_t size() const { return refs.size(); }
    double mean_outline_length() const;
    // The glyphs at `positions`, in that order (a shard's slice).
    GlyphSurvey subset(const std::vector<std::uint32_t>& positions) const;
};
// Throws like prepare_glyphs (naming the glyph) before any training.
NOC_API_EXPORT GlyphSurvey survey_glyphs(const FontFace& font, const std::vector<GlyphRef>& glyphs,
                                         double margin = kDefaultMargin);
// Throws InvalidArgument unless spread is in [1, 24] texels and margin in [0, 24] (bake() checks).
NOC_API_EXPORT void check_sdf_range(double spread, double margin);
// The model --model auto takes for a mean visible outline length (choose_model's rule).
NOC_API_EXPORT ModelConfig choose_model(double mean_outline_length);

// The one training loop of bake and refine: `glyphs` in groups of `group` (0: all at once), each
// group trained by `trainer` — from its glyphs' models in `initial` (all glyphs' parameters in the
// cache buffer layout of `config`) when given, else from the seeded initialisation — and its
// models scattered into `params` (the same layout); `done(result, shapes)` sees each
// group's result. Returns the training seconds.
using GroupDoneFn =
    std::function<void(const TrainResult& result, const std::vector<const PreparedShape*>& shapes)>;
// Glyphs before `start` (a group boundary) are left as they are in `params`.
NOC_API_EXPORT double train_in_groups(Trainer& trainer, const ModelConfig& config,
                                      const std::vector<PreparedGlyph>& glyphs, int group, int size,
                                      double spread, const std::vector<float>* initial,
                                      std::vector<float>& params, const BakeProgressFn& progress,
                                      const GroupDoneFn& done = {}, std::uint32_t start = 0);
// The same over `count` glyphs that `prepare(first, last)` hands over a group at a time (glyphs
// [first, last), prepared then and dropped after the group).
using PrepareGroupFn =
    std::function<std::vector<PreparedGlyph>(std::uint32_t first, std::uint32_t last)>;
NOC_API_EXPORT double train_in_groups(Trainer& trainer, const ModelConfig& config,
                                      std::uint32_t count, const PrepareGroupFn& prepare, int group,
                                      int size, double spread, const std::vector<float>* initial,
                                      std::vector<float>& params, const BakeProgressFn& progress,
                                      const GroupDoneFn& done = {}, std::uint32_t start = 0);

// The first `done` glyphs of a bake's pack (its glyphs, masks and models, with every other field
// as it is) and a "partial" = "done/N" note: what BakeOptions::checkpoint receives.
NOC_API_EXPORT NocPack partial_pack(const NocPack& pack, std::uint32_t done);

// The group size a bake of `glyphs` glyphs with `options` trains with on `device`.
NOC_API_EXPORT int bake_group_size(const DeviceInfo& device, const BakeOptions& options,
                                   std::uint32_t glyphs);

// Bakes the given glyphs (from `font`) or characters.
NOC_API_EXPORT BakeResult bake(Runtime& runtime, const FontFace& font,
                               const std::vector<PreparedGlyph>& glyphs, const BakeOptions& options,
                               const BakeProgressFn& progress = {});
NOC_API_EXPORT BakeResult bake(Runtime& runtime, const FontFace& font,
                               const std::vector<char32_t>& chars, const BakeOptions& options,
                               const BakeProgressFn& progress = {});
// The glyphs of a survey, each prepared again when its group trains: memory for one group's
// outlines instead of every glyph's (what `noc bake` runs).
NOC_API_EXPORT BakeResult bake(Runtime& runtime, const FontFace& font, const GlyphSurvey& glyphs,
                               const BakeOptions& options, const BakeProgressFn& progress = {});

} // namespace noc

#pragma once
// The offline evaluation (docs/design.md, "Evaluation"; the paper's Table 1) as named steps:
// match each evaluated glyph to its model, infer every model by batch-fused inference into the
// texture pool, render candidates and cache references through the render path, score them
// against the cache reference and the vector reference, average per font and overall, and
// write the renders, residuals, metrics.json and the figure. evaluate() runs them in order.
#include "noc/eval/eval_methods.hpp"
#include "noc/eval/metrics.hpp"
#include "noc/export/noc_api_export.h"
#include "noc/font/prepared_glyph.hpp"
#include "noc/inference/pool_backend.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/runtime.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace noc {

struct NOC_API_EXPORT EvalFont {
    std::string stem;                  // the font file's stem: its name in tables and folders
    std::vector<PreparedGlyph> glyphs; // the evaluated characters (the references' outlines)
    NocPack pack;                      // the models
};

struct NOC_API_EXPORT EvalSettings {
    int infer_size = 64;   // textures inferred at this size (64: Table 1; more: re-inference)
    int render_size = 512; // pixels per side of each glyph's render
    PoolBackend backend = PoolBackend::Buffer;
};

// Evaluated glyph `glyph` of font `font` is served by model `model` of that font's pack.
struct NOC_API_EXPORT EvalGlyph {
    std::size_t font = 0, glyph = 0;
    std::uint32_t model = 0;
};

struct NOC_API_EXPORT EvalRenders {
    std::vector<std::vector<float>> candidate;       // the models' renders
    std::vector<std::vector<float>> cache_reference; // the exact SDF at the same texel centres
};

struct NOC_API_EXPORT GlyphScore {
    std::string font;
    char32_t codepoint = 0;
    QualityScores cache, vector;
    QualityScores reference_gap; // cache reference vs vector reference: the SDF's own limit
};

struct NOC_API_EXPORT ScoreMeans {
    QualityScores cache, vector;
};

struct NOC_API_EXPORT EvalSummary {
    std::vector<std::string> fonts; // in evaluation order
    std::map<std::string, ScoreMeans> per_font;
    ScoreMeans overall;
    QualityScores reference_gap;
};

struct NOC_API_EXPORT EvalInference {
    std::uint64_t band_texels = 0, total_texels = 0;
    double seconds = 0;
    std::size_t launches = 0;
};

// A baseline's renders scored like the NOC's.
struct NOC_API_EXPORT MethodReport {
    MethodResult result;
    std::vector<GlyphScore> scores;
    EvalSummary summary;
};

struct NOC_API_EXPORT EvalReport {
    bool noc = true; // the NOC was evaluated (inference, renders.candidate, scores, summary)
    std::vector<EvalGlyph> glyphs;
    EvalInference inference;
    EvalRenders renders; // cache_reference: always
    std::vector<GlyphScore> scores;
    EvalSummary summary;
    std::vector<MethodReport> baselines; // in the order asked for
};

// Step 1. Throws InvalidArgument when a pack lacks a glyph, was baked from another outline of
// it, or the packs use different model configurations.
NOC_API_EXPORT std::vector<EvalGlyph> match_glyphs(const std::vector<EvalFont>& fonts);
// Step 2: candidates through batch-fused inference (coarse to fine at another size) and the
// cache references, both through the render path.
NOC_API_EXPORT EvalRenders render_glyphs(Runtime& runtime, const std::vector<EvalFont>& fonts,
                                         const std::vector<EvalGlyph>& glyphs,
                                         const EvalSettings& settings,
                                         EvalInference* inference = nullptr);
// Step 2 without the NOC: every glyph of every font (no packs needed) and the cache references.
NOC_API_EXPORT std::vector<EvalGlyph> all_glyphs(const std::vector<EvalFont>& fonts);
NOC_API_EXPORT std::vector<std::vector<float>>
render_cache_references(Runtime& runtime, const std::vector<EvalFont>& fonts,
                        const std::vector<EvalGlyph>& glyphs, const EvalSettings& settings);
// A baseline trained on each font's evaluated glyphs (its outlines, keyed by codepoint) and
// rendered at settings.render_size (baseline_eval.cpp).
NOC_API_EXPORT MethodResult render_baseline(Runtime& runtime, const std::vector<EvalFont>& fonts,
                                            const std::vector<EvalGlyph>& glyphs, EvalMethod method,
                                            const BaselineOptions& options,
                                            const EvalSettings& settings);
// Step 3: scores against both references (the vector reference computed here), over the cores.
NOC_API_EXPORT std::vector<GlyphScore> score_glyphs(const std::vector<EvalFont>& fonts,
                                                    const std::vector<EvalGlyph>& glyphs,
                                                    const EvalRenders& renders,
                                                    const EvalSettings& settings);
// Step 4: means per font and overall.
NOC_API_EXPORT EvalSummary summarize(const std::vector<EvalFont>& fonts,
                                     const std::vector<GlyphScore>& scores);

// Every step for `methods` (the NOC unless left out; its packs are needed only then).
NOC_API_EXPORT EvalReport evaluate(Runtime& runtime, const std::vector<EvalFont>& fonts,
                                   const EvalSettings& settings,
                                   const std::vector<EvalMethod>& methods = {EvalMethod::Noc},
                                   const BaselineOptions& options = {});

// Outputs. metrics.json's text; the table laid out like the paper's Table 1 (PxRMSE × 1e3).
NOC_API_EXPORT std::string metrics_json(const std::string& device, const EvalSettings& settings,
                                        const std::vector<EvalFont>& fonts,
                                        const EvalReport& report);
NOC_API_EXPORT std::string table1_markdown(const EvalSummary& summary);
// Table 1 with a column group per method (the NOC first when evaluated, then the baselines),
// against the vector reference (vector = true; then with the exact SDF's own group, the
// classical texture the cache reference is) or the cache reference.
NOC_API_EXPORT std::string table1_methods_markdown(const EvalReport& report, bool vector);
// <dir>/<font>/U+XXXX.png (candidate) and .residual.png (|candidate - cache reference|), 16-bit.
NOC_API_EXPORT void write_glyph_images(const std::string& dir, const EvalReport& report,
                                       const EvalSettings& settings);
// A word with one glyph per font (cycling), its renders over its residual maps ×10, 8-bit.
// Returns false (and writes nothing) when no character of the word was evaluated.
NOC_API_EXPORT bool write_figure(const std::string& path, const std::u32string& word,
                                 const EvalReport& report, const EvalSettings& settings);

} // namespace noc

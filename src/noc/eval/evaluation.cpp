#include "noc/eval/evaluation.hpp"

#include "noc/eval/eval_methods.hpp"
#include "noc/eval/json_writer.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/image/image_io.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <thread>

namespace noc {

namespace {

struct Mean {
    double psnr = 0, ssim = 0, rmse = 0;
    int n = 0;
    void add(const QualityScores& q) { psnr += q.psnr, ssim += q.ssim, rmse += q.rmse, ++n; }
    QualityScores get() const {
        QualityScores q;
        if (n) q.psnr = psnr / n, q.ssim = ssim / n, q.rmse = rmse / n;
        return q;
    }
};

void put_scores(JsonWriter& j, const QualityScores& q) {
    j.begin_object()
        .key("psnr")
        .value(q.psnr)
        .key("ssim")
        .value(q.ssim)
        .key("rmse")
        .value(q.rmse)
        .end_object();
}

void put_training(JsonWriter& j, const TrainSettings& t) {
    j.begin_object();
    j.key("iterations").value(static_cast<long long>(t.iterations));
    j.key("batch").value(static_cast<long long>(t.batch));
    j.key("lr").value(t.lr).key("lr_decay").value(t.lr_decay);
    j.key("decay_every").value(static_cast<long long>(t.decay_every));
    j.key("adam_beta1").value(t.adam.beta1).key("adam_beta2").value(t.adam.beta2);
    j.key("adam_eps").value(t.adam.eps).key("smooth_l1_beta").value(t.huber_beta);
    j.key("seed").value(static_cast<long long>(t.seed));
    j.key("frac_centres").value(t.frac_centres).key("frac_near").value(t.frac_near);
    j.key("near_samples").value(static_cast<long long>(t.samples.near));
    j.key("band_samples").value(static_cast<long long>(t.samples.band));
    j.key("near_offset").value(t.samples.near_offset);
    j.end_object();
}

// The texture size the evaluated glyphs are fitted to (one for all).
int fit_size(const std::vector<EvalFont>& fonts, const std::vector<EvalGlyph>& glyphs) {
    if (glyphs.empty())
        throw Error(ErrorKind::InvalidArgument, "evaluation: no glyphs to evaluate");
    const int S = fonts.at(glyphs[0].font).glyphs.at(glyphs[0].glyph).fit.size;
    for (const EvalGlyph& g : glyphs)
        if (fonts[g.font].glyphs[g.glyph].fit.size != S)
            throw Error(ErrorKind::InvalidArgument,
                        "evaluation: the glyphs are fitted to different texture sizes");
    return S;
}

// A method's scores: per glyph, per font and overall.
void put_method_scores(JsonWriter& j, const std::vector<GlyphScore>& scores,
                       const EvalSummary& summary) {
    j.key("glyphs").begin_array();
    for (const GlyphScore& s : scores) {
        j.begin_object().key("font").value(s.font);
        j.key("codepoint").value(static_cast<long long>(s.codepoint));
        j.key("cache");
        put_scores(j, s.cache);
        j.key("vector");
        put_scores(j, s.vector);
        j.end_object();
    }
    j.end_array();
    j.key("fonts").begin_object();
    for (const std::string& f : summary.fonts) {
        const ScoreMeans& m = summary.per_font.at(f);
        j.key(f).begin_object().key("cache");
        put_scores(j, m.cache);
        j.key("vector");
        put_scores(j, m.vector);
        j.end_object();
    }
    j.end_object();
    j.key("overall").begin_object().key("cache");
    put_scores(j, summary.overall.cache);
    j.key("vector");
    put_scores(j, summary.overall.vector);
    j.end_object();
}

// The spread r of the evaluated packs' SDFs (match_glyphs checks that they agree): candidates and
// references are rendered with it, so a pack of another r than the default keeps its ramp.
double eval_spread(const std::vector<EvalFont>& fonts, const std::vector<EvalGlyph>& glyphs) {
    return glyphs.empty() ? kDefaultSpread : fonts[glyphs[0].font].pack.spread;
}

// The render settings of a glyph rendered at R pixels from an S-texel grid.
RenderSettings eval_render_settings(double spread, int R, int S) {
    RenderSettings rs;
    rs.pixels_per_texel = float(R) / float(S); // k in texels of the model's grid
    rs.spread = static_cast<float>(spread);
    return rs;
}

// The glyphs' exact SDFs at the centres of the inference grid. The spread in texels of that
// grid keeps the sdf in the units of the trained model.
std::vector<SdfGrid> exact_grids(Runtime& rt, const std::vector<EvalFont>& fonts,
                                 const std::vector<EvalGlyph>& glyphs, int infer, int S) {
    std::vector<const PreparedShape*> shapes;
    for (const EvalGlyph& g : glyphs)
        shapes.push_back(&fonts[g.font].glyphs[g.glyph].shape);
    std::vector<PreparedShape> scaled;
    if (infer != S) {
        double f = double(infer) / S;
        for (const PreparedShape* s : shapes) {
            PreparedShape c = *s;
            for (PreparedSegment& seg : c.segments)
                seg.p0 = f * seg.p0, seg.p1 = f * seg.p1, seg.p2 = f * seg.p2;
            scaled.push_back(std::move(c));
        }
        for (std::size_t i = 0; i < shapes.size(); ++i)
            shapes[i] = &scaled[i];
    }
    SdfSampler sampler(rt);
    return sampler.sample_grids(sampler.upload(shapes), infer,
                                eval_spread(fonts, glyphs) * infer / S);
}

} // namespace

std::vector<EvalGlyph> match_glyphs(const std::vector<EvalFont>& fonts) {
    std::vector<EvalGlyph> out;
    for (std::size_t f = 0; f < fonts.size(); ++f) {
        const NocPack& pk = fonts[f].pack;
        if (f > 0 &&
            (pk.config != fonts[0].pack.config || pk.texture_size != fonts[0].pack.texture_size))
            throw Error(ErrorKind::InvalidArgument,
                        "evaluation: the packs use different model configurations");
        if (f > 0 && pk.spread != fonts[0].pack.spread) {
            char why[160];
            std::snprintf(why, sizeof why,
                          "evaluation: the packs hold SDFs of different spreads (%g and %g "
                          "texels): evaluate them separately",
                          fonts[0].pack.spread, pk.spread);
            throw Error(ErrorKind::InvalidArgument, why);
        }
        for (std::size_t g = 0; g < fonts[f].glyphs.size(); ++g) {
            const PreparedGlyph& glyph = fonts[f].glyphs[g];
            char32_t c = glyph.outline.codepoint;
            if (glyph.fit.size != static_cast<int>(pk.texture_size) ||
                glyph.fit.margin != pk.margin)
                throw Error(ErrorKind::InvalidArgument,
                            "evaluation: the pack of " + fonts[f].stem + " has " +
                                std::to_string(pk.texture_size) + "x" +
                                std::to_string(pk.texture_size) + " textures with a margin of " +
                                std::to_string(pk.margin) + ", the glyphs are fitted to " +
                                std::to_string(glyph.fit.size) + " and " +
                                std::to_string(glyph.fit.margin));
            std::uint32_t m = 0;
            while (m < pk.glyphs.size() && pk.glyphs[m].codepoint != c)
                ++m;
            if (m == pk.glyphs.size())
                throw Error(ErrorKind::MissingGlyph, "evaluation: the pack of " + fonts[f].stem +
                                                         " has no " + codepoint_label(c));
            if (std::fabs(pk.glyphs[m].fit_scale - glyph.fit.scale) > 1e-9 * pk.glyphs[m].fit_scale)
                throw Error(ErrorKind::InvalidArgument, "evaluation: the pack of " + fonts[f].stem +
                                                            " was baked from another outline of " +
                                                            codepoint_label(c));
            out.push_back({f, g, m});
        }
    }
    return out;
}

EvalRenders render_glyphs(Runtime& rt, const std::vector<EvalFont>& fonts,
                          const std::vector<EvalGlyph>& glyphs, const EvalSettings& settings,
                          EvalInference* inference) {
    if (fonts.empty() || glyphs.empty())
        throw Error(ErrorKind::InvalidArgument, "evaluation: no glyphs to evaluate");
    const int S = static_cast<int>(fonts[0].pack.texture_size);
    const int R = settings.render_size;
    std::vector<const NocPack*> packs;
    for (const EvalFont& f : fonts)
        packs.push_back(&f.pack);
    std::vector<PackGlyphRef> refs;
    for (const EvalGlyph& g : glyphs)
        refs.push_back({static_cast<std::uint32_t>(g.font), g.model});
    // Candidates: batch-fused inference into the pool; cache references beside them.
    PackTextures textures(rt, packs, refs, settings.infer_size, settings.backend);
    if (inference) {
        inference->band_texels = textures.plan().band_texels;
        inference->total_texels = textures.plan().total_texels;
        inference->seconds = textures.seconds();
        inference->launches = textures.launches();
    }
    TexturePool& pool = textures.pool();
    const std::uint32_t N = static_cast<std::uint32_t>(glyphs.size());
    RenderPath path(rt);
    const RenderSettings rs = eval_render_settings(eval_spread(fonts, glyphs), R, S);
    EvalRenders out;
    out.candidate.resize(N);
    for (std::uint32_t i = 0; i < N; ++i)
        out.candidate[i] = path.render_slot(pool, textures.slots()[i], R, R, rs);
    out.cache_reference = render_cache_references(rt, fonts, glyphs, settings);
    return out;
}

std::vector<EvalGlyph> all_glyphs(const std::vector<EvalFont>& fonts) {
    std::vector<EvalGlyph> out;
    for (std::size_t f = 0; f < fonts.size(); ++f)
        for (std::size_t g = 0; g < fonts[f].glyphs.size(); ++g)
            out.push_back({f, g, 0});
    fit_size(fonts, out);
    return out;
}

std::vector<std::vector<float>> render_cache_references(Runtime& rt,
                                                        const std::vector<EvalFont>& fonts,
                                                        const std::vector<EvalGlyph>& glyphs,
                                                        const EvalSettings& settings) {
    const int S = fit_size(fonts, glyphs), R = settings.render_size;
    const std::uint32_t N = static_cast<std::uint32_t>(glyphs.size());
    TexturePool pool(rt, settings.infer_size, settings.backend);
    std::vector<PoolSlot> slots = pool.allocate(N);
    std::vector<SdfGrid> exact = exact_grids(rt, fonts, glyphs, settings.infer_size, S);
    for (std::uint32_t i = 0; i < N; ++i)
        pool.write(slots[i], exact[i].sdf);
    RenderPath path(rt);
    const RenderSettings rs = eval_render_settings(eval_spread(fonts, glyphs), R, S);
    std::vector<std::vector<float>> out(N);
    for (std::uint32_t i = 0; i < N; ++i)
        out[i] = path.render_slot(pool, slots[i], R, R, rs);
    return out;
}

std::vector<GlyphScore> score_glyphs(const std::vector<EvalFont>& fonts,
                                     const std::vector<EvalGlyph>& glyphs,
                                     const EvalRenders& renders, const EvalSettings& settings) {
    const std::size_t N = glyphs.size();
    if (renders.candidate.size() != N || renders.cache_reference.size() != N)
        throw Error(ErrorKind::InvalidArgument, "evaluation: renders do not match the glyphs");
    const int S = fit_size(fonts, glyphs);
    const int R = settings.render_size;
    std::vector<GlyphScore> scores(N);
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::future<void>> jobs;
    for (unsigned t = 0; t < threads; ++t)
        jobs.push_back(std::async(std::launch::async, [&, t] {
            for (std::size_t i = t; i < N; i += threads) {
                const EvalFont& font = fonts[glyphs[i].font];
                const PreparedGlyph& glyph = font.glyphs[glyphs[i].glyph];
                std::vector<float> vref = coverage_reference(glyph.shape, S, R, R);
                GlyphScore& s = scores[i];
                s.font = font.stem;
                s.codepoint = glyph.outline.codepoint;
                s.cache = score_images(renders.candidate[i], renders.cache_reference[i], R, R);
                s.vector = score_images(renders.candidate[i], vref, R, R);
                s.reference_gap = score_images(renders.cache_reference[i], vref, R, R);
            }
        }));
    for (auto& j : jobs)
        j.get();
    return scores;
}

EvalSummary summarize(const std::vector<EvalFont>& fonts, const std::vector<GlyphScore>& scores) {
    std::map<std::string, Mean> cache, vector;
    Mean all_cache, all_vector, gap;
    for (const GlyphScore& s : scores) {
        cache[s.font].add(s.cache);
        vector[s.font].add(s.vector);
        all_cache.add(s.cache);
        all_vector.add(s.vector);
        gap.add(s.reference_gap);
    }
    EvalSummary out;
    for (const EvalFont& f : fonts) {
        out.fonts.push_back(f.stem);
        out.per_font[f.stem] = {cache[f.stem].get(), vector[f.stem].get()};
    }
    out.overall = {all_cache.get(), all_vector.get()};
    out.reference_gap = gap.get();
    return out;
}

EvalReport evaluate(Runtime& rt, const std::vector<EvalFont>& fonts, const EvalSettings& settings,
                    const std::vector<EvalMethod>& methods, const BaselineOptions& options) {
    if (methods.empty())
        throw Error(ErrorKind::InvalidArgument, "evaluation: no method to evaluate");
    EvalReport r;
    r.noc = std::find(methods.begin(), methods.end(), EvalMethod::Noc) != methods.end();
    if (r.noc) {
        r.glyphs = match_glyphs(fonts);
        r.renders = render_glyphs(rt, fonts, r.glyphs, settings, &r.inference);
        r.scores = score_glyphs(fonts, r.glyphs, r.renders, settings);
        r.summary = summarize(fonts, r.scores);
    } else {
        r.glyphs = all_glyphs(fonts);
        r.renders.cache_reference = render_cache_references(rt, fonts, r.glyphs, settings);
    }
    for (EvalMethod m : methods) {
        if (m == EvalMethod::Noc) continue;
        MethodReport b;
        b.result = render_baseline(rt, fonts, r.glyphs, m, options, settings);
        EvalRenders renders{b.result.candidate, r.renders.cache_reference};
        b.scores = score_glyphs(fonts, r.glyphs, renders, settings);
        b.summary = summarize(fonts, b.scores);
        r.baselines.push_back(std::move(b));
    }
    return r;
}

std::string metrics_json(const std::string& device, const EvalSettings& settings,
                         const std::vector<EvalFont>& fonts, const EvalReport& report) {
    JsonWriter j;
    j.begin_object().key("device").value(device);
    j.key("settings").begin_object();
    j.key("infer_size").value(static_cast<long long>(settings.infer_size));
    j.key("render_size").value(static_cast<long long>(settings.render_size));
    j.key("texture_size").value(static_cast<long long>(fonts.at(0).pack.texture_size));
    j.key("backend").value(pool_backend_name(settings.backend));
    j.key("model").value(fonts[0].pack.config.describe());
    j.key("packs").begin_object();
    for (const EvalFont& f : fonts) {
        j.key(f.stem).begin_object();
        if (f.pack.has_training) {
            j.key("training");
            put_training(j, f.pack.training);
        }
        for (const auto& kv : f.pack.notes)
            j.key(kv.first).value(kv.second);
        j.end_object();
    }
    j.end_object().end_object();
    if (report.noc) put_method_scores(j, report.scores, report.summary);
    if (!report.baselines.empty()) {
        // Every method in one place, with its size and times; the NOC's scores stay above too.
        j.key("methods").begin_object();
        if (report.noc) {
            j.key("noc").begin_object();
            j.key("model").value(fonts[0].pack.config.describe());
            j.key("parameters_per_glyph")
                .value(static_cast<long long>(fonts[0].pack.config.total_params()));
            put_method_scores(j, report.scores, report.summary);
            j.end_object();
        }
        for (const MethodReport& b : report.baselines) {
            j.key(eval_method_name(b.result.method)).begin_object();
            j.key("model").value(b.result.model);
            j.key("parameters_per_glyph").value(static_cast<long long>(b.result.params_per_glyph));
            j.key("train_seconds").value(b.result.train_seconds);
            j.key("render_seconds").value(b.result.render_seconds);
            put_method_scores(j, b.scores, b.summary);
            j.end_object();
        }
        j.end_object();
    }
    j.key("cache_reference_vs_vector");
    put_scores(j, report.noc ? report.summary.reference_gap
                             : report.baselines.at(0).summary.reference_gap);
    j.end_object();
    return j.str() + "\n";
}

std::string table1_markdown(const EvalSummary& s) {
    std::string out =
        "| font | PSNR (cache) | SSIM (cache) | PxRMSE x1e3 (cache) | PSNR (vector) | "
        "SSIM (vector) | PxRMSE x1e3 (vector) |\n|---|---|---|---|---|---|---|\n";
    auto row = [&](const std::string& name, const ScoreMeans& m) {
        char buf[512];
        std::snprintf(buf, sizeof buf, "| %s | %.2f | %.4f | %.4f | %.2f | %.4f | %.4f |\n",
                      name.c_str(), m.cache.psnr, m.cache.ssim, m.cache.rmse * 1e3, m.vector.psnr,
                      m.vector.ssim, m.vector.rmse * 1e3);
        out += buf;
    };
    for (const std::string& f : s.fonts)
        row(f, s.per_font.at(f));
    row("Overall", s.overall);
    return out;
}

std::string table1_methods_markdown(const EvalReport& report, bool vector) {
    struct Column {
        std::string title;
        const EvalSummary* summary;
    };
    std::vector<Column> cols;
    if (report.noc) cols.push_back({eval_method_title(EvalMethod::Noc), &report.summary});
    for (const MethodReport& b : report.baselines)
        cols.push_back({eval_method_title(b.result.method), &b.summary});
    if (cols.empty()) return {};
    // Against the vector reference the classical row too: the exact SDF at the texel centres
    // (the cache reference itself), alpha-tested the same way.
    EvalSummary exact;
    if (vector) {
        const std::vector<GlyphScore>& scores =
            report.noc ? report.scores : report.baselines[0].scores;
        std::map<std::string, Mean> per_font;
        Mean all;
        for (const GlyphScore& g : scores) {
            per_font[g.font].add(g.reference_gap);
            all.add(g.reference_gap);
        }
        exact.fonts = cols[0].summary->fonts;
        for (const std::string& f : exact.fonts)
            exact.per_font[f].vector = per_font[f].get();
        exact.overall.vector = all.get();
        cols.push_back({"exact SDF", &exact});
    }
    const char* ref = vector ? "vector" : "cache";
    std::string out = "| font |", rule = "|---|";
    for (const Column& c : cols) {
        out += " " + c.title + " PSNR (" + ref + ") | SSIM | PxRMSE x1e3 |";
        rule += "---|---|---|";
    }
    out += "\n" + rule + "\n";
    auto row = [&](const std::string& name,
                   const ScoreMeans& (*pick)(const EvalSummary&, const std::string&)) {
        out += "| " + name + " |";
        for (const Column& c : cols) {
            const ScoreMeans& m = pick(*c.summary, name);
            const QualityScores& q = vector ? m.vector : m.cache;
            char buf[128];
            std::snprintf(buf, sizeof buf, " %.2f | %.4f | %.4f |", q.psnr, q.ssim, q.rmse * 1e3);
            out += buf;
        }
        out += "\n";
    };
    const EvalSummary& first = *cols[0].summary;
    for (const std::string& f : first.fonts)
        row(f, [](const EvalSummary& s, const std::string& n) -> const ScoreMeans& {
            return s.per_font.at(n);
        });
    row("Overall",
        [](const EvalSummary& s, const std::string&) -> const ScoreMeans& { return s.overall; });
    return out;
}

void write_glyph_images(const std::string& dir, const EvalReport& report,
                        const EvalSettings& settings) {
    namespace fs = std::filesystem;
    const int R = settings.render_size;
    // The NOC's as U+XXXX.png, a baseline's as U+XXXX.<method>.png; residuals beside each.
    auto write = [&](const std::vector<GlyphScore>& scores,
                     const std::vector<std::vector<float>>& candidate, const std::string& suffix) {
        for (std::size_t i = 0; i < scores.size(); ++i) {
            fs::path d = fs::path(dir) / scores[i].font;
            std::error_code ec;
            fs::create_directories(d, ec);
            if (ec)
                throw Error(ErrorKind::Io,
                            d.string() + ": cannot create directory: " + ec.message());
            std::string base = (d / codepoint_label(scores[i].codepoint)).string() + suffix;
            const std::vector<float>& cand = candidate[i];
            const std::vector<float>& cref = report.renders.cache_reference[i];
            write_png(base + ".png", cand.data(), R, R, 1, PngDepth::Bits16);
            std::vector<float> res(cand.size());
            for (std::size_t k = 0; k < res.size(); ++k)
                res[k] = std::fabs(cand[k] - cref[k]);
            write_png(base + ".residual.png", res.data(), R, R, 1, PngDepth::Bits16);
        }
    };
    if (report.noc) write(report.scores, report.renders.candidate, "");
    for (const MethodReport& b : report.baselines)
        write(b.scores, b.result.candidate, std::string(".") + eval_method_name(b.result.method));
}

bool write_figure(const std::string& path, const std::u32string& word, const EvalReport& report,
                  const EvalSettings& settings) {
    const int R = settings.render_size;
    const std::size_t N = report.scores.size();
    std::size_t fonts = report.summary.fonts.size();
    std::vector<std::size_t> picks;
    for (std::size_t k = 0; k < word.size() && fonts > 0; ++k) {
        std::size_t font = k % fonts;
        long found = -1;
        for (std::size_t i = 0; i < N; ++i)
            if (report.glyphs[i].font == font && report.scores[i].codepoint == word[k])
                found = static_cast<long>(i);
        if (found < 0)
            for (std::size_t i = 0; i < N; ++i)
                if (report.scores[i].codepoint == word[k]) found = static_cast<long>(i);
        if (found >= 0) picks.push_back(static_cast<std::size_t>(found));
    }
    if (picks.empty()) return false;
    int W = R * static_cast<int>(picks.size()), H = 2 * R;
    std::vector<float> fig(std::size_t(W) * H, 0.0f);
    for (std::size_t k = 0; k < picks.size(); ++k) {
        const std::vector<float>& cand = report.renders.candidate[picks[k]];
        const std::vector<float>& cref = report.renders.cache_reference[picks[k]];
        for (int y = 0; y < R; ++y)
            for (int x = 0; x < R; ++x) {
                std::size_t src = std::size_t(y) * R + x;
                fig[std::size_t(y) * W + k * R + x] = cand[src];
                fig[std::size_t(y + R) * W + k * R + x] =
                    std::min(1.0f, 10.0f * std::fabs(cand[src] - cref[src]));
            }
    }
    write_png(path, fig.data(), W, H, 1, PngDepth::Bits8);
    return true;
}

} // namespace noc

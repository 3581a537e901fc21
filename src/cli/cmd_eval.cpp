// noc eval: the offline evaluation of SPEC §6 (the paper's Table 1). Bakes the fonts (or takes
// --packs), infers every glyph with batch-fused inference into the texture pool, renders each
// at 512×512 through the render path, and scores it against the cache reference (the exact
// SDF sampled at the same texel centres, rendered through the same path) and the vector
// reference (exact area coverage), writing renders, residuals, metrics.json and the "Neuro"
// figure.
#include "args.hpp"
#include "bake_job.hpp"
#include "char_set.hpp"
#include "commands.hpp"
#include "json_writer.hpp"
#include "noc/atomic_file.hpp"
#include "noc/batch_fused_inference.hpp"
#include "noc/coverage_reference.hpp"
#include "noc/image_io.hpp"
#include "noc/metrics.hpp"
#include "noc/render_path.hpp"
#include "noc/sdf_sampler.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <map>
#include <thread>

namespace noc::cli {

namespace {

constexpr int kRender = 512;

struct FontRun {
    std::string stem;
    std::vector<PreparedGlyph> glyphs;
    NocPack pack;
};

struct GlyphScore {
    std::string font;
    char32_t codepoint = 0;
    QualityScores cache, vector;
};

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

} // namespace

int cmd_eval(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"--fonts", "--packs", "--chars", "--out", "--iterations", "--batch", "--seed",
               "--infer-size", "--device", "--backend", "--word"},
              {}, {"--fonts", "--packs"});
    std::vector<std::string> fonts = args.all("--fonts");
    for (const std::string& p : args.positional())
        fonts.push_back(p);
    if (fonts.empty())
        Args::fail("noc eval: --fonts FONT... is required (the outlines are the references)");
    if (!args.has("--out")) Args::fail("noc eval: --out DIR is required");
    std::vector<char32_t> chars = parse_char_set(args.get("--chars", "A-Za-z0-9"));
    int infer = static_cast<int>(args.get_int("--infer-size", kDefaultTextureSize, 8, 2048));
    TrainSettings ts;
    ts.iterations = static_cast<int>(args.get_int("--iterations", ts.iterations, 1, 1000000));
    ts.batch = static_cast<int>(args.get_int("--batch", ts.batch, 32, 1 << 24));
    ts.seed = static_cast<std::uint64_t>(args.get_int("--seed", 1, 0, 0x7FFFFFFF));
    ts.validate();
    std::string out_dir = args.get("--out");

    Runtime rt(args.get("--device"));
    PoolBackend backend = parse_pool_backend(args.get("--backend"), rt.info());
    std::printf("device: %s (%s); texture pool backend: %s; inference at %dx%d\n",
                rt.info().name.c_str(), rt.info().platform.c_str(), pool_backend_name(backend),
                infer, infer);

    // Packs by font name, when given.
    std::map<std::string, NocPack> packs;
    for (const std::string& p : args.all("--packs")) {
        NocPack pack = read_nocpack(p);
        packs[pack.font_name] = std::move(pack);
    }
    std::vector<FontRun> runs;
    for (const std::string& path : fonts) {
        FontFace font(path);
        FontRun run;
        run.stem = font.stem();
        for (char32_t c : chars)
            run.glyphs.push_back(prepare_glyph(font, c));
        auto it = packs.find(run.stem);
        if (it != packs.end()) {
            run.pack = it->second;
        } else {
            if (!args.all("--packs").empty())
                throw Error(ErrorKind::InvalidArgument, "noc eval: no pack for font " + run.stem);
            std::printf("baking %s (%zu glyphs, %d iterations)\n", run.stem.c_str(),
                        run.glyphs.size(), ts.iterations);
            std::fflush(stdout);
            run.pack = bake_font(rt, font, run.glyphs, ts, 0, false).pack;
        }
        runs.push_back(std::move(run));
    }

    // Which model of which pack serves each evaluated glyph.
    struct Item {
        std::size_t run;
        std::size_t glyph;   // in run.glyphs
        std::uint32_t model; // in run.pack
    };
    std::vector<Item> items;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const NocPack& pk = runs[r].pack;
        if (r > 0 && pk.config != runs[0].pack.config)
            throw Error(ErrorKind::InvalidArgument,
                        "noc eval: the packs use different model configurations");
        for (std::size_t g = 0; g < runs[r].glyphs.size(); ++g) {
            char32_t c = runs[r].glyphs[g].outline.codepoint;
            std::uint32_t m = 0;
            while (m < pk.glyphs.size() && pk.glyphs[m].codepoint != c)
                ++m;
            if (m == pk.glyphs.size())
                throw Error(ErrorKind::InvalidArgument, "noc eval: the pack of " + runs[r].stem +
                                                            " has no " + codepoint_label(c));
            if (std::fabs(pk.glyphs[m].fit_scale - runs[r].glyphs[g].fit.scale) >
                1e-9 * pk.glyphs[m].fit_scale)
                throw Error(ErrorKind::InvalidArgument, "noc eval: the pack of " + runs[r].stem +
                                                            " was baked from another outline of " +
                                                            codepoint_label(c));
            items.push_back({r, g, m});
        }
    }
    const ModelConfig config = runs[0].pack.config;
    const int S = static_cast<int>(runs[0].pack.texture_size);
    const std::uint32_t N = static_cast<std::uint32_t>(items.size());

    // The cache group, the masks at the inference size, BFI into the pool.
    std::vector<CacheBufferLayout> layouts;
    for (const FontRun& r : runs)
        layouts.emplace_back(config, static_cast<std::uint32_t>(r.pack.glyphs.size()));
    std::vector<float> scratch;
    CacheBuffer cache(rt, config, N, [&](std::uint32_t i) -> const std::vector<float>& {
        scratch =
            layouts[items[i].run].gather_model(items[i].model, runs[items[i].run].pack.params);
        return scratch;
    });
    std::vector<std::uint8_t> masks;
    std::size_t n64 = std::size_t(S) * S;
    for (const Item& it : items) {
        const auto& m = runs[it.run].pack.masks;
        masks.insert(masks.end(), m.begin() + it.model * n64, m.begin() + (it.model + 1) * n64);
    }
    BatchFusedInference bfi(rt, config, backend, default_bfi_options(rt.info()));
    if (infer != S) {
        // Coarse to fine: infer at the trained size first, and re-infer only the texels within
        // 1.5 texels of the outline by that texture (see refine_masks).
        TexturePool coarse(rt, S, backend);
        std::vector<PoolSlot> cs = coarse.allocate(N);
        bfi.run(bfi.plan(cache, masks, S, cs), cache, coarse);
        masks = refine_masks(coarse.read(cs), masks, S, infer, 1.5 / (2 * kDefaultSpread));
    }
    TexturePool pool(rt, infer, backend);
    std::vector<PoolSlot> slots = pool.allocate(N);
    std::vector<PoolSlot> ref_slots = pool.allocate(N);
    BfiPlan plan = bfi.plan(cache, masks, infer, slots);
    BfiStats st = bfi.run(plan, cache, pool);
    std::printf(
        "batch-fused inference: %u models, %llu band texels of %llu, %.3f s (%zu launches)\n", N,
        static_cast<unsigned long long>(plan.band_texels),
        static_cast<unsigned long long>(plan.total_texels), st.seconds, st.launches);

    // Cache references: exact sdf at the same texel centres, into the pool beside the
    // candidates, rendered through the same path.
    SdfSampler sampler(rt);
    std::vector<const PreparedShape*> shapes;
    for (const Item& it : items)
        shapes.push_back(&runs[it.run].glyphs[it.glyph].shape);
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
    // Spread in texels of the inference grid keeps sdf in the units of the trained model.
    double spread = kDefaultSpread * infer / S;
    std::vector<SdfGrid> exact = sampler.sample_grids(sampler.upload(shapes), infer, spread);
    for (std::uint32_t i = 0; i < N; ++i)
        pool.write(ref_slots[i], exact[i].sdf);

    RenderPath path(rt);
    RenderSettings rs;
    rs.pixels_per_texel = float(kRender) / float(S); // k in texels of the model's grid
    std::vector<std::vector<float>> cand(N), cref(N), vref(N);
    for (std::uint32_t i = 0; i < N; ++i) {
        cand[i] = path.render_slot(pool, slots[i], kRender, kRender, rs);
        cref[i] = path.render_slot(pool, ref_slots[i], kRender, kRender, rs);
    }
    // Scoring and the vector reference on the host, spread over the cores.
    std::vector<GlyphScore> scores(N);
    std::vector<QualityScores> gap(N); // cache reference vs vector reference: the SDF's own limit
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::future<void>> jobs;
    for (unsigned t = 0; t < threads; ++t)
        jobs.push_back(std::async(std::launch::async, [&, t] {
            for (std::uint32_t i = t; i < N; i += threads) {
                const Item& it = items[i];
                vref[i] =
                    coverage_reference(runs[it.run].glyphs[it.glyph].shape, S, kRender, kRender);
                scores[i].font = runs[it.run].stem;
                scores[i].codepoint = runs[it.run].glyphs[it.glyph].outline.codepoint;
                scores[i].cache = score_images(cand[i], cref[i], kRender, kRender);
                scores[i].vector = score_images(cand[i], vref[i], kRender, kRender);
                gap[i] = score_images(cref[i], vref[i], kRender, kRender);
            }
        }));
    for (auto& j : jobs)
        j.get();

    // Files.
    namespace fs = std::filesystem;
    for (std::uint32_t i = 0; i < N; ++i) {
        fs::path dir = fs::path(out_dir) / scores[i].font;
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec)
            throw Error(ErrorKind::Io, dir.string() + ": cannot create directory: " + ec.message());
        std::string base = (dir / codepoint_label(scores[i].codepoint)).string();
        write_png(base + ".png", cand[i].data(), kRender, kRender, 1, PngDepth::Bits16);
        std::vector<float> res(cand[i].size());
        for (std::size_t k = 0; k < res.size(); ++k)
            res[k] = std::fabs(cand[i][k] - cref[i][k]);
        write_png(base + ".residual.png", res.data(), kRender, kRender, 1, PngDepth::Bits16);
    }
    std::map<std::string, Mean> font_cache, font_vector;
    Mean all_cache, all_vector, all_gap;
    for (const QualityScores& q : gap)
        all_gap.add(q);
    for (const GlyphScore& s : scores) {
        font_cache[s.font].add(s.cache);
        font_vector[s.font].add(s.vector);
        all_cache.add(s.cache);
        all_vector.add(s.vector);
    }
    JsonWriter j;
    j.begin_object().key("device").value(rt.info().name);
    j.key("settings").begin_object();
    j.key("infer_size")
        .value(static_cast<long long>(infer))
        .key("render_size")
        .value(static_cast<long long>(kRender));
    j.key("texture_size")
        .value(static_cast<long long>(S))
        .key("backend")
        .value(pool_backend_name(backend));
    j.key("model").value(config.describe());
    j.key("packs").begin_object();
    for (const FontRun& r : runs) {
        j.key(r.stem).begin_object();
        for (const auto& kv : r.pack.settings)
            j.key(kv.first).value(kv.second);
        j.end_object();
    }
    j.end_object().end_object();
    j.key("glyphs").begin_array();
    for (const GlyphScore& s : scores) {
        j.begin_object()
            .key("font")
            .value(s.font)
            .key("codepoint")
            .value(static_cast<long long>(s.codepoint));
        j.key("cache");
        put_scores(j, s.cache);
        j.key("vector");
        put_scores(j, s.vector);
        j.end_object();
    }
    j.end_array();
    j.key("fonts").begin_object();
    for (const auto& kv : font_cache) {
        j.key(kv.first).begin_object().key("cache");
        put_scores(j, kv.second.get());
        j.key("vector");
        put_scores(j, font_vector[kv.first].get());
        j.end_object();
    }
    j.end_object();
    j.key("overall").begin_object().key("cache");
    put_scores(j, all_cache.get());
    j.key("vector");
    put_scores(j, all_vector.get());
    j.end_object();
    j.key("cache_reference_vs_vector");
    put_scores(j, all_gap.get());
    j.end_object();
    std::string json = j.str() + "\n";
    fs::create_directories(out_dir);
    write_file_atomically((fs::path(out_dir) / "metrics.json").string(), json.data(), json.size());

    // The table, laid out like the paper's Table 1 (PxRMSE scaled by 1e3).
    std::printf("\n| font | PSNR (cache) | SSIM (cache) | PxRMSE x1e3 (cache) | PSNR (vector) | "
                "SSIM (vector) | PxRMSE x1e3 (vector) |\n|---|---|---|---|---|---|---|\n");
    auto row = [](const std::string& name, const QualityScores& c, const QualityScores& v) {
        std::printf("| %s | %.2f | %.4f | %.4f | %.2f | %.4f | %.4f |\n", name.c_str(), c.psnr,
                    c.ssim, c.rmse * 1e3, v.psnr, v.ssim, v.rmse * 1e3);
    };
    for (const FontRun& r : runs)
        row(r.stem, font_cache[r.stem].get(), font_vector[r.stem].get());
    row("Overall", all_cache.get(), all_vector.get());
    QualityScores g = all_gap.get();
    std::printf(
        "\nthe exact SDF at these texel centres (cache reference) against the vector reference: "
        "PSNR %.2f dB, SSIM %.4f, PxRMSE %.4f x1e-3\n",
        g.psnr, g.ssim, g.rmse * 1e3);

    // Figure 3: a word with one glyph per font, its renders over its residual maps (x10).
    std::u32string word;
    for (char32_t c : decode_utf8(args.get("--word", "Neuro")))
        word += c;
    std::vector<int> picks;
    for (std::size_t k = 0; k < word.size(); ++k) {
        std::size_t r = k % runs.size();
        int found = -1;
        for (std::uint32_t i = 0; i < N; ++i)
            if (items[i].run == r && scores[i].codepoint == word[k]) found = static_cast<int>(i);
        if (found < 0)
            for (std::uint32_t i = 0; i < N; ++i)
                if (scores[i].codepoint == word[k]) found = static_cast<int>(i);
        if (found >= 0) picks.push_back(found);
    }
    if (!picks.empty()) {
        int W = kRender * static_cast<int>(picks.size()), H = 2 * kRender;
        std::vector<float> fig(std::size_t(W) * H, 0.0f);
        for (std::size_t k = 0; k < picks.size(); ++k)
            for (int y = 0; y < kRender; ++y)
                for (int x = 0; x < kRender; ++x) {
                    std::size_t src = std::size_t(y) * kRender + x;
                    std::size_t i = static_cast<std::size_t>(picks[k]);
                    fig[std::size_t(y) * W + k * kRender + x] = cand[i][src];
                    fig[std::size_t(y + kRender) * W + k * kRender + x] =
                        std::min(1.0f, 10.0f * std::fabs(cand[i][src] - cref[i][src]));
                }
        write_png((fs::path(out_dir) / "figure3.png").string(), fig.data(), W, H, 1,
                  PngDepth::Bits8);
    }
    std::printf("\nwrote %s/metrics.json, renders and residuals per glyph, and figure3.png\n",
                out_dir.c_str());
    return 0;
}

} // namespace noc::cli

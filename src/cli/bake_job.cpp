#include "bake_job.hpp"

#include "progress.hpp"

#include <cstdio>
#include <sstream>

namespace noc::cli {

namespace {
std::string num(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}
} // namespace

void print_error_summary(const char* label, const ModelErrorReport& r) {
    std::printf("%s error (texels): band centres rms %.4f max %.4f | centres within 1.5 rms %.4f "
                "max %.4f | random band rms %.4f max %.4f | random within 1.5 rms %.4f max %.4f\n",
                label, r.centres.rms, r.centres.max, r.centres_near.rms, r.centres_near.max,
                r.random.rms, r.random.max, r.random_near.rms, r.random_near.max);
}

BakeOutput bake_font(Runtime& rt, const FontFace& font, const std::vector<PreparedGlyph>& glyphs,
                     const TrainSettings& ts, int group, bool measure_errors) {
    ModelConfig config;
    BakeOutput b;
    NocPack& pack = b.pack;
    const std::uint32_t N = static_cast<std::uint32_t>(glyphs.size());
    CacheBufferLayout layout(config, N);
    pack.config = config;
    pack.font_name = font.stem();
    pack.font_family = font.family();
    pack.units_per_em = font.units_per_em();
    pack.texture_size = kDefaultTextureSize;
    pack.margin = kDefaultMargin;
    pack.spread = kDefaultSpread;
    pack.params.assign(layout.total_floats(), 0.0f);
    pack.settings = {{"iterations", std::to_string(ts.iterations)},
                     {"batch", std::to_string(ts.batch)},
                     {"seed", std::to_string(ts.seed)},
                     {"lr", num(ts.lr)},
                     {"lr_decay", num(ts.lr_decay) + " every " + std::to_string(ts.decay_every)},
                     {"smooth_l1_beta", num(ts.huber_beta)},
                     {"batch_mix", "centres " + num(ts.frac_centres) + ", near " +
                                       num(ts.frac_near) + ", band rest"},
                     {"device", rt.info().name}};
    Trainer trainer(rt, config, ts);
    std::uint32_t step = group > 0 ? static_cast<std::uint32_t>(group) : N;
    for (std::uint32_t first = 0; first < N; first += step) {
        std::uint32_t last = std::min(N, first + step);
        std::vector<const PreparedShape*> shapes;
        std::vector<std::uint32_t> keys;
        for (std::uint32_t g = first; g < last; ++g) {
            shapes.push_back(&glyphs[g].shape);
            keys.push_back(glyphs[g].outline.codepoint);
        }
        std::string label = "bake " + font.stem();
        if (step < N)
            label += " [" + std::to_string(first + 1) + "-" + std::to_string(last) + "/" +
                     std::to_string(N) + "]";
        ProgressReporter reporter(label);
        TrainResult r =
            trainer.train(shapes, keys, kDefaultTextureSize, kDefaultSpread, std::ref(reporter));
        reporter.finish();
        b.train_seconds += r.seconds;
        for (std::uint32_t g = first; g < last; ++g) {
            layout.scatter_model(g, r.layout.gather_model(g - first, r.params), pack.params);
            const SdfGrid& grid = r.exact[g - first];
            pack.masks.insert(pack.masks.end(), grid.mask.begin(), grid.mask.end());
        }
        if (measure_errors) {
            std::vector<ModelErrorReport> rep =
                measure_model_error(rt, r.layout, r.params, shapes, r.exact, kDefaultSpread);
            b.errors.insert(b.errors.end(), rep.begin(), rep.end());
        }
    }
    for (const PreparedGlyph& g : glyphs) {
        PackGlyph pg;
        pg.codepoint = g.outline.codepoint;
        pg.glyph_index = g.outline.glyph_index;
        pg.fit_scale = g.fit.scale;
        pg.fit_offset_x = g.fit.offset.x;
        pg.fit_offset_y = g.fit.offset.y;
        pg.advance = g.outline.metrics.advance;
        pg.bearing_x = g.outline.metrics.bearing_x;
        pg.bearing_y = g.outline.metrics.bearing_y;
        pg.width = g.outline.metrics.width;
        pg.height = g.outline.metrics.height;
        pack.glyphs.push_back(pg);
    }
    pack.settings.push_back({"train_seconds", num(b.train_seconds)});
    return b;
}

} // namespace noc::cli

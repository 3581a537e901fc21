#include "noc/eval/model_accuracy.hpp"

#include "noc/inference/batch_fused_inference.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/random.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace noc {

namespace {
constexpr double kNear = 1.5; // texels: where the paper's Table 1 is decided

// The textures at the trained size through batch-fused inference, glyph after glyph.
std::vector<float> infer_centres(Runtime& rt, const CacheBufferLayout& layout,
                                 const std::vector<float>& params,
                                 const std::vector<SdfGrid>& exact) {
    const std::uint32_t N = layout.models();
    const int S = exact[0].size;
    std::vector<float> scratch;
    CacheBuffer cache(rt, layout.config(), N, [&](std::uint32_t i) -> const std::vector<float>& {
        scratch = layout.gather_model(i, params);
        return scratch;
    });
    std::vector<std::uint8_t> masks;
    for (const SdfGrid& g : exact)
        masks.insert(masks.end(), g.mask.begin(), g.mask.end());
    PoolBackend backend = default_pool_backend(rt.info());
    TexturePool pool(rt, S, backend);
    std::vector<PoolSlot> slots = pool.allocate(N);
    BatchFusedInference bfi(rt, layout.config(), backend, default_bfi_options(rt.info()));
    bfi.run(bfi.plan(cache, masks, S, slots), cache, pool);
    return pool.read(slots);
}

} // namespace

void ErrorStats::add(double e) {
    e = std::fabs(e);
    sum2_ += e * e;
    max = std::isnan(max) || std::isnan(e) ? std::numeric_limits<double>::quiet_NaN()
                                           : std::max(max, e);
    ++count;
}

void ErrorStats::merge(const ErrorStats& o) {
    sum2_ += o.sum2_;
    max = std::isnan(max) || std::isnan(o.max) ? std::numeric_limits<double>::quiet_NaN()
                                               : std::max(max, o.max);
    count += o.count;
}

void ErrorStats::finish() {
    rms = count ? std::sqrt(sum2_ / double(count)) : 0;
}

std::vector<ModelAccuracy> measure_model_accuracy(Runtime& rt, const CacheBufferLayout& layout,
                                                  const std::vector<float>& params,
                                                  const std::vector<const PreparedShape*>& shapes,
                                                  const std::vector<SdfGrid>& exact, double spread,
                                                  int random_per_glyph, std::uint64_t seed) {
    if (shapes.size() != exact.size() || shapes.size() != layout.models() || exact.empty() ||
        params.size() != layout.total_floats())
        throw Error(ErrorKind::InvalidArgument, "measure_model_accuracy: inconsistent inputs");
    const int S = exact[0].size;
    std::vector<float> tex = infer_centres(rt, layout, params, exact);
    std::size_t n = static_cast<std::size_t>(S) * S;
    std::vector<ModelAccuracy> out(shapes.size());
    const ModelConfig& cfg = layout.config();
    for (std::size_t g = 0; g < shapes.size(); ++g) {
        ModelAccuracy& r = out[g];
        std::vector<std::uint32_t> band;
        for (std::size_t i = 0; i < n; ++i) {
            if (exact[g].mask[i] != mask_byte(MaskState::Band)) continue;
            band.push_back(static_cast<std::uint32_t>(i));
            double e = (double(tex[g * n + i]) - exact[g].sdf[i]) * 2 * spread;
            r.centres.add(e);
            if (std::fabs(exact[g].d[i]) < kNear) r.centres_near.add(e);
        }
        std::vector<float> model = layout.gather_model(static_cast<std::uint32_t>(g), params);
        SplitMix64 rng(seed + g);
        for (int k = 0; k < random_per_glyph && !band.empty(); ++k) {
            std::uint32_t t = band[std::min(
                band.size() - 1, static_cast<std::size_t>(rng.uniform() * double(band.size())))];
            int row = static_cast<int>(t) / S, col = static_cast<int>(t) % S;
            Vec2 p{col + rng.uniform(), S - row - 1 + rng.uniform()};
            double d = signed_distance(*shapes[g], p);
            double pred = std::clamp(ref_predict(cfg, model, {p.x / S, p.y / S}), 0.0, 1.0);
            double e = (pred - normalized_sdf(d, spread)) * 2 * spread;
            r.random.add(e);
            if (std::fabs(d) < kNear) r.random_near.add(e);
        }
        r.centres.finish();
        r.centres_near.finish();
        r.random.finish();
        r.random_near.finish();
    }
    return out;
}

ModelAccuracy merge_accuracy(const std::vector<ModelAccuracy>& accuracies) {
    ModelAccuracy m;
    for (const ModelAccuracy& r : accuracies) {
        m.centres.merge(r.centres);
        m.centres_near.merge(r.centres_near);
        m.random.merge(r.random);
        m.random_near.merge(r.random_near);
    }
    m.centres.finish();
    m.centres_near.finish();
    m.random.finish();
    m.random_near.finish();
    return m;
}

} // namespace noc

#include "noc/model_error.hpp"

#include "noc/errors.hpp"
#include "noc/model_init.hpp"
#include "noc/model_kernels.hpp"
#include "noc/model_reference.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

namespace {
constexpr double kNear = 1.5; // texels: where the paper's Table 1 is decided
}

void ErrorStats::add(double e) {
    e = std::fabs(e);
    sum2_ += e * e;
    sum_ += e;
    max = std::max(max, e);
    ++count;
}

void ErrorStats::merge(const ErrorStats& o) {
    sum2_ += o.sum2_;
    sum_ += o.sum_;
    max = std::max(max, o.max);
    count += o.count;
}

void ErrorStats::finish() {
    rms = count ? std::sqrt(sum2_ / double(count)) : 0;
    mean_abs = count ? sum_ / double(count) : 0;
}

std::vector<ModelErrorReport> measure_model_error(Runtime& rt, const CacheBufferLayout& layout,
                                                  const std::vector<float>& params,
                                                  const std::vector<const PreparedShape*>& shapes,
                                                  const std::vector<SdfGrid>& exact, double spread,
                                                  int random_per_glyph, std::uint64_t seed) {
    if (shapes.size() != exact.size() || shapes.size() != layout.models() || exact.empty())
        throw Error(ErrorKind::InvalidArgument, "measure_model_error: inconsistent inputs");
    int S = exact[0].size;
    std::vector<std::uint8_t> masks;
    for (const SdfGrid& g : exact)
        masks.insert(masks.end(), g.mask.begin(), g.mask.end());
    std::vector<float> tex = infer_textures(rt, layout, params, masks, S);
    std::size_t n = static_cast<std::size_t>(S) * S;
    std::vector<ModelErrorReport> out(shapes.size());
    const ModelConfig& cfg = layout.config();
    for (std::size_t g = 0; g < shapes.size(); ++g) {
        ModelErrorReport& r = out[g];
        std::vector<std::uint32_t> band;
        for (std::size_t i = 0; i < n; ++i) {
            if (exact[g].mask[i] != static_cast<std::uint8_t>(MaskState::Band)) continue;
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

ModelErrorReport merge_reports(const std::vector<ModelErrorReport>& reports) {
    ModelErrorReport m;
    for (const ModelErrorReport& r : reports) {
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

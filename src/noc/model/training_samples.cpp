#include "noc/model/training_samples.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/random.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

namespace {

double piece_length(const PreparedSegment& s) {
    // Control polygon length: within a small factor of the arc length, enough for weighting.
    auto len = [](Vec2 a, Vec2 b) { return std::sqrt(dot(b - a, b - a)); };
    return s.quadratic ? 0.5 * (len(s.p0, s.p1) + len(s.p1, s.p2) + len(s.p0, s.p2))
                       : len(s.p0, s.p2);
}

} // namespace

TrainingSamples build_training_samples(SdfSampler& sampler, const DeviceShapes& device_shapes,
                                       const std::vector<const PreparedShape*>& shapes,
                                       const std::vector<SdfGrid>& grids, double spread,
                                       const std::vector<std::uint64_t>& seeds,
                                       const SampleSettings& settings) {
    if (shapes.size() != grids.size() || shapes.size() != seeds.size() ||
        shapes.size() != device_shapes.glyphs)
        throw Error(ErrorKind::InvalidArgument,
                    "build_training_samples: inconsistent glyph counts");
    if (settings.near < 0 || settings.band < 0 || settings.near > (1 << 22) ||
        settings.band > (1 << 22))
        throw Error(ErrorKind::InvalidArgument,
                    "build_training_samples: sample counts out of range");

    // Random points (near and band sections) for every glyph, then one SDF launch for all.
    std::vector<Vec2> pts;
    std::vector<std::uint32_t> owner;
    std::vector<std::uint32_t> first(shapes.size()), count_near(shapes.size()),
        count_band(shapes.size());
    for (std::size_t g = 0; g < shapes.size(); ++g) {
        const PreparedShape& s = *shapes[g];
        const SdfGrid& grid = grids[g];
        int S = grid.size;
        SplitMix64 rng(seeds[g] ^ 0x5A5A5A5A5A5A5A5Aull);
        first[g] = static_cast<std::uint32_t>(pts.size());
        std::vector<double> cdf;
        std::vector<std::size_t> visible;
        double total = 0;
        for (std::size_t i = 0; i < s.segments.size(); ++i)
            if (s.segments[i].visible) {
                total += piece_length(s.segments[i]);
                cdf.push_back(total);
                visible.push_back(i);
            }
        if (total > 0)
            for (int i = 0; i < settings.near; ++i) {
                double u = rng.uniform() * total;
                std::size_t k = static_cast<std::size_t>(
                    std::lower_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
                k = std::min(k, visible.size() - 1);
                Vec2 p = prepared_point(s.segments[visible[k]], rng.uniform());
                double radius = (i % 2 ? spread + 1.0 : settings.near_offset) * rng.uniform();
                double angle = 2 * M_PI * rng.uniform();
                p = p + Vec2{radius * std::cos(angle), radius * std::sin(angle)};
                if (p.x < 0 || p.y < 0 || p.x > S || p.y > S) continue;
                pts.push_back(p);
                owner.push_back(static_cast<std::uint32_t>(g));
            }
        count_near[g] = static_cast<std::uint32_t>(pts.size()) - first[g];
        std::vector<std::uint32_t> band;
        for (std::uint32_t i = 0; i < grid.mask.size(); ++i)
            if (grid.mask[i] == mask_byte(MaskState::Band)) band.push_back(i);
        if (!band.empty())
            for (int i = 0; i < settings.band; ++i) {
                std::uint32_t t = band[static_cast<std::size_t>(rng.uniform() *
                                                                static_cast<double>(band.size()))];
                int row = static_cast<int>(t) / S, col = static_cast<int>(t) % S;
                pts.push_back({col + rng.uniform(), S - row - 1 + rng.uniform()});
                owner.push_back(static_cast<std::uint32_t>(g));
            }
        count_band[g] = static_cast<std::uint32_t>(pts.size()) - first[g] - count_near[g];
    }
    SdfSamples exact = sampler.sample_points(device_shapes, pts, owner, spread);

    TrainingSamples out;
    for (std::size_t g = 0; g < shapes.size(); ++g) {
        const SdfGrid& grid = grids[g];
        double S = grid.size;
        std::uint32_t begin = static_cast<std::uint32_t>(out.samples.size() / 4);
        auto push = [&](Vec2 p, float sdf) {
            out.samples.insert(out.samples.end(), {float(p.x / S), float(p.y / S), sdf, 0.0f});
        };
        std::uint32_t nc = 0, nn = 0, nb = 0;
        for (int row = 0; row < grid.size; ++row)
            for (int col = 0; col < grid.size; ++col) {
                std::size_t i = static_cast<std::size_t>(row) * grid.size + col;
                if (grid.mask[i] != mask_byte(MaskState::Band)) continue;
                push(texel_centre(col, row, grid.size), grid.sdf[i]);
                ++nc;
            }
        for (std::uint32_t i = first[g]; i < first[g] + count_near[g]; ++i) {
            // Near points outside the band carry no information inference uses.
            if (exact.mask[i] != mask_byte(MaskState::Band)) continue;
            push(pts[i], exact.sdf[i]);
            ++nn;
        }
        for (std::uint32_t i = first[g] + count_near[g];
             i < first[g] + count_near[g] + count_band[g]; ++i) {
            push(pts[i], exact.sdf[i]);
            ++nb;
        }
        out.info.insert(out.info.end(), {begin, nc, nn, nb});
    }
    return out;
}

} // namespace noc

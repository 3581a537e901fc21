#include "noc/model/pixel_samples.hpp"

#include "noc/geometry/coverage_reference.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/random.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

namespace noc {

std::vector<int> pixel_frame_sizes(const ImagePhaseSettings& s, std::uint64_t seed) {
    std::vector<int> sizes{s.display_size};
    SplitMix64 rng(seed ^ 0x1F1F1F1F1F1F1F1Full);
    const int lo = std::max(16, s.display_size / 2), hi = std::min(4096, 2 * s.display_size);
    for (int i = 0; i < s.random_sizes; ++i)
        sizes.push_back(lo + static_cast<int>(rng.uniform() * (hi - lo + 1)) % (hi - lo + 1));
    return sizes;
}

namespace {

// One glyph's pixels over all its frames, before the cap.
std::vector<float> glyph_pixels(const PreparedShape& shape, int S, double spread,
                                const std::vector<int>& sizes, int subrows, bool exact_sdf) {
    std::vector<float> out;
    for (int N : sizes) {
        const std::vector<float> cov = coverage_reference(shape, S, N, N, subrows);
        // k pixels per texel; frames magnify enough that the render's fill floor (k >= 1/(2r))
        // never applies, so the opacity is exactly clamp(2 r k (sdf - 0.5) + 0.5).
        const double k = double(N) / S;
        const float slope = static_cast<float>(2.0 * spread * k);
        auto partial = [&](int c, int r) {
            if (c < 0 || r < 0 || c >= N || r >= N) return false;
            float v = cov[std::size_t(r) * N + c];
            return v > 0.0f && v < 1.0f;
        };
        for (int r = 0; r < N; ++r)
            for (int c = 0; c < N; ++c) {
                // The edge's pixels and their neighbours: where the render is decided.
                bool take = false;
                for (int dr = -1; dr <= 1 && !take; ++dr)
                    for (int dc = -1; dc <= 1 && !take; ++dc)
                        take = partial(c + dc, r + dr);
                if (!take) continue;
                float target = cov[std::size_t(r) * N + c];
                if (exact_sdf) {
                    const double d =
                        signed_distance(shape, {(c + 0.5) * S / N, S - (r + 0.5) * S / N});
                    target = static_cast<float>(std::clamp(k * d + 0.5, 0.0, 1.0));
                }
                out.insert(out.end(),
                           {float((c + 0.5) / N), float(1.0 - (r + 0.5) / N), target, slope});
            }
    }
    return out;
}

// The texture's own texel centres within edge_texels of the outline, as weighted SDF samples.
void add_edge_centres(const PreparedShape& shape, int S, double spread, const ImagePhaseSettings& s,
                      std::vector<float>& out) {
    if (s.edge_texels <= 0 || s.edge_weight <= 0 || s.weight <= 0) return;
    const double slope = 2.0 * spread * double(s.display_size) / S;
    const float w = static_cast<float>(-s.edge_weight * s.weight * slope * slope);
    for (int r = 0; r < S; ++r)
        for (int c = 0; c < S; ++c) {
            const Vec2 p = texel_centre(c, r, S);
            const double d = signed_distance(shape, p);
            if (!(std::fabs(d) <= s.edge_texels)) continue;
            out.insert(out.end(), {float(p.x / S), float(p.y / S),
                                   static_cast<float>(normalized_sdf(d, spread)), w});
        }
}

} // namespace

PixelSamples build_pixel_samples(const std::vector<const PreparedShape*>& shapes, int S,
                                 double spread, const std::vector<std::uint64_t>& seeds,
                                 const ImagePhaseSettings& s) {
    if (shapes.size() != seeds.size())
        throw Error(ErrorKind::InvalidArgument, "build_pixel_samples: one seed per glyph");
    if (S < 1 || S > 4096 || !(spread > 0))
        throw Error(ErrorKind::InvalidArgument, "build_pixel_samples: texture size or spread");
    const std::size_t G = shapes.size();
    for (std::size_t g = 0; g < G; ++g)
        for (int N : pixel_frame_sizes(s, seeds[g]))
            if (double(N) / S < 0.5 / spread)
                throw Error(ErrorKind::InvalidArgument,
                            "image phase: a frame of " + std::to_string(N) +
                                " pixels is too small for textures of " + std::to_string(S));
    std::vector<std::vector<float>> per(G);
    // Coverage is host work (the vector reference); glyphs are independent, so they share the
    // machine's cores, and the result does not depend on how many there are.
    const unsigned threads = std::max(
        1u, std::min<unsigned>(std::thread::hardware_concurrency(), static_cast<unsigned>(G)));
    auto work = [&](unsigned t) {
        for (std::size_t g = t; g < G; g += threads) {
            std::vector<float> px =
                glyph_pixels(*shapes[g], S, spread, pixel_frame_sizes(s, seeds[g]), s.subrows,
                             s.target == ImageTarget::ExactSdf);
            const std::size_t n = px.size() / 4, cap = static_cast<std::size_t>(s.max_pixels);
            if (n > cap) {
                // A deterministic subset: a partial Fisher-Yates shuffle of the pixels.
                SplitMix64 rng(seeds[g] ^ 0x2E2E2E2E2E2E2E2Eull);
                for (std::size_t i = 0; i < cap; ++i) {
                    std::size_t j = i + static_cast<std::size_t>(rng.uniform() * double(n - i));
                    j = std::min(j, n - 1);
                    for (int q = 0; q < 4; ++q)
                        std::swap(px[4 * i + q], px[4 * j + q]);
                }
                px.resize(4 * cap);
            }
            add_edge_centres(*shapes[g], S, spread, s, px);
            per[g] = std::move(px);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(work, t);
    work(0);
    for (std::thread& th : pool)
        th.join();
    PixelSamples out;
    for (std::size_t g = 0; g < G; ++g) {
        out.info.push_back(static_cast<std::uint32_t>(out.pixels.size() / 4));
        out.info.push_back(static_cast<std::uint32_t>(per[g].size() / 4));
        out.pixels.insert(out.pixels.end(), per[g].begin(), per[g].end());
    }
    return out;
}

} // namespace noc

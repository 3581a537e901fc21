// The image phase's pixels against the vector reference: every pixel is the centre of a frame's
// pixel at the edge or beside it, with that pixel's coverage and the frame's slope; the display
// size is always a frame; draws are repeatable and the cap holds.
#include "support/test_helpers.hpp"

#include "noc/geometry/coverage_reference.hpp"
#include "noc/model/pixel_samples.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

using namespace noc;

TEST_CASE("image-phase pixels are edge pixels of the frames with their coverage",
          "[model][image]") {
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'o', U'T'});
    std::vector<const PreparedShape*> shapes = test::shapes_of(glyphs);
    ImagePhaseSettings s;
    s.display_size = 128;
    s.random_sizes = 1;
    s.subrows = 16;
    s.edge_weight = 0; // pixels alone first
    const std::vector<std::uint64_t> seeds = {11, 12};
    PixelSamples px = build_pixel_samples(shapes, 64, 4.0, seeds, s);
    REQUIRE(px.info.size() == 4);
    REQUIRE(px.pixels.size() == 4u * (px.info[1] + px.info[3]));
    CHECK(px.info[2] == px.info[1]);
    for (std::size_t g = 0; g < 2; ++g) {
        INFO("glyph " << g);
        std::vector<int> sizes = pixel_frame_sizes(s, seeds[g]);
        REQUIRE(sizes.size() == 2);
        CHECK(sizes[0] == 128);
        CHECK(sizes[1] >= 64);
        CHECK(sizes[1] <= 256);
        std::map<float, int> frame_of_slope;
        std::map<int, std::vector<float>> cov;
        for (int N : sizes) {
            frame_of_slope[static_cast<float>(2.0 * 4.0 * N / 64.0)] = N;
            cov[N] = coverage_reference(*shapes[g], 64, N, N, s.subrows);
        }
        std::size_t edge = 0;
        for (std::uint32_t i = 0; i < px.info[2 * g + 1]; ++i) {
            const float* p = &px.pixels[4 * (px.info[2 * g] + i)];
            REQUIRE(frame_of_slope.count(p[3]) == 1);
            const int N = frame_of_slope[p[3]];
            // The unit square with y up: column x N - 0.5, row (1 - y) N - 0.5.
            const double c = double(p[0]) * N - 0.5, r = (1.0 - double(p[1])) * N - 0.5;
            REQUIRE(std::fabs(c - std::round(c)) < 1e-3);
            REQUIRE(std::fabs(r - std::round(r)) < 1e-3);
            const int ci = static_cast<int>(std::lround(c)), ri = static_cast<int>(std::lround(r));
            REQUIRE(p[2] == cov[N][std::size_t(ri) * N + ci]);
            edge += p[2] > 0 && p[2] < 1;
            // Every pixel is at the edge or beside an edge pixel.
            bool near_edge = false;
            for (int dr = -1; dr <= 1; ++dr)
                for (int dc = -1; dc <= 1; ++dc) {
                    int rr = ri + dr, cc = ci + dc;
                    if (rr < 0 || cc < 0 || rr >= N || cc >= N) continue;
                    float v = cov[N][std::size_t(rr) * N + cc];
                    near_edge = near_edge || (v > 0 && v < 1);
                }
            REQUIRE(near_edge);
        }
        // Every edge pixel of every frame is there.
        std::size_t want = 0;
        for (int N : sizes)
            for (float v : cov[N])
                want += v > 0 && v < 1;
        CHECK(edge == want);
    }
    // Repeatable, and capped by a subset of the same pixels.
    CHECK(build_pixel_samples(shapes, 64, 4.0, seeds, s).pixels == px.pixels);
    s.max_pixels = 100;
    PixelSamples few = build_pixel_samples(shapes, 64, 4.0, seeds, s);
    CHECK(few.info[1] == 100);
    CHECK(few.info[3] == 100);
    std::set<std::array<float, 4>> all;
    for (std::size_t i = 0; i < px.pixels.size() / 4; ++i)
        all.insert(
            {px.pixels[4 * i], px.pixels[4 * i + 1], px.pixels[4 * i + 2], px.pixels[4 * i + 3]});
    for (std::size_t i = 0; i < few.pixels.size() / 4; ++i)
        CHECK(all.count({few.pixels[4 * i], few.pixels[4 * i + 1], few.pixels[4 * i + 2],
                         few.pixels[4 * i + 3]}) == 1);
    // The edge's texel centres: every centre of the 64 grid within edge_texels of the outline,
    // after the pixels, as an SDF sample weighted by what a unit error costs a display pixel.
    s.max_pixels = 1 << 17;
    s.edge_weight = 0.5;
    s.weight = 0.1;
    PixelSamples with = build_pixel_samples(shapes, 64, 4.0, seeds, s);
    for (std::size_t g = 0; g < 2; ++g) {
        const std::uint32_t pixels = px.info[2 * g + 1];
        const float* first = &with.pixels[4 * with.info[2 * g]];
        CHECK(std::equal(first, first + 4 * pixels, &px.pixels[4 * px.info[2 * g]]));
        std::size_t want = 0;
        for (int r = 0; r < 64; ++r)
            for (int c = 0; c < 64; ++c)
                want += std::fabs(signed_distance(*shapes[g], texel_centre(c, r, 64))) <= 1.5;
        REQUIRE(with.info[2 * g + 1] == pixels + want);
        const float w = static_cast<float>(-0.5 * 0.1 * std::pow(2 * 4.0 * 128 / 64, 2));
        for (std::uint32_t i = pixels; i < with.info[2 * g + 1]; ++i) {
            const float* p = first + 4 * i;
            REQUIRE(p[3] == w);
            const double d = signed_distance(*shapes[g], {p[0] * 64.0, p[1] * 64.0});
            CHECK(p[2] == Approx(normalized_sdf(d, 4.0)).margin(1e-6));
        }
    }
    // Too small a frame for the texture's texels is refused.
    s.display_size = 16;
    s.random_sizes = 0;
    CHECK_THROWS_AS(build_pixel_samples(shapes, 256, 4.0, seeds, s), Error);
}

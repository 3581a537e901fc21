// The seeded benchmark scene generator: reproducible, and every field within its range with
// the distribution the header promises.
#include "noc/render/scene.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

using namespace noc;

namespace {

bool same_instance(const GlyphInstance& a, const GlyphInstance& b) {
    return a.texture == b.texture && a.x == b.x && a.y == b.y && a.size == b.size &&
           a.rotation == b.rotation && a.depth == b.depth &&
           std::memcmp(a.color, b.color, sizeof a.color) == 0;
}

bool same_scene(const Scene& a, const Scene& b) {
    if (a.width != b.width || a.height != b.height || a.instances.size() != b.instances.size())
        return false;
    for (std::size_t i = 0; i < a.instances.size(); ++i)
        if (!same_instance(a.instances[i], b.instances[i])) return false;
    return true;
}

// The q-quantile of `v` (sorted copy).
double quantile(std::vector<float> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * double(v.size() - 1))];
}

} // namespace

TEST_CASE("scenes follow their seed", "[render][scene]") {
    SceneSettings s;
    s.instances = 500;
    s.seed = 9;
    Scene a = generate_scene(s, 12), b = generate_scene(s, 12);
    CHECK(same_scene(a, b));
    s.seed = 10;
    Scene c = generate_scene(s, 12);
    REQUIRE(c.instances.size() == a.instances.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.instances.size(); ++i)
        differ += !same_instance(a.instances[i], c.instances[i]);
    CHECK(differ == a.instances.size());
}

TEST_CASE("scene instances lie within their ranges", "[render][scene]") {
    SceneSettings s;
    s.instances = 20000;
    s.seed = 3;
    s.min_size = 8;
    s.max_size = 64;
    s.width = 1280;
    s.height = 720;
    const std::uint32_t textures = 7;
    Scene sc = generate_scene(s, textures);
    CHECK(sc.width == 1280);
    CHECK(sc.height == 720);
    REQUIRE(sc.instances.size() == 20000);

    std::vector<std::size_t> per_texture(textures, 0);
    std::vector<float> sizes;
    float min_rot = 10, max_rot = -10;
    double depth_sum = 0;
    const float pi = static_cast<float>(M_PI);
    for (const GlyphInstance& g : sc.instances) {
        REQUIRE(g.texture < textures);
        ++per_texture[g.texture];
        CHECK(g.size >= s.min_size);
        CHECK(g.size <= s.max_size);
        sizes.push_back(g.size);
        CHECK(g.x >= 0);
        CHECK(g.x <= float(s.width));
        CHECK(g.y >= 0);
        CHECK(g.y <= float(s.height));
        CHECK(g.rotation >= -pi);
        CHECK(g.rotation <= pi);
        min_rot = std::min(min_rot, g.rotation);
        max_rot = std::max(max_rot, g.rotation);
        CHECK(g.depth >= 0);
        CHECK(g.depth < 1);
        depth_sum += g.depth;
        for (int k = 0; k < 3; ++k) {
            CHECK(g.color[k] >= 0.2f);
            CHECK(g.color[k] <= 1.0f);
        }
        CHECK(g.color[3] == 1.0f);
    }
    // Textures uniform: each of 7 gets about 20000 / 7 = 2857.
    for (std::size_t n : per_texture)
        CHECK(std::fabs(double(n) - 20000.0 / textures) < 300);
    // Rotations cover the whole circle, both signs.
    CHECK(min_rot < -3.0f);
    CHECK(max_rot > 3.0f);
    CHECK(depth_sum / 20000 == Approx(0.5).margin(0.02));
    // Log-uniform sizes: quantile q at min * (max / min)^q; uniform sizes would put the
    // median at 36, not 22.6.
    CHECK(quantile(sizes, 0.5) == Approx(std::sqrt(8.0 * 64.0)).epsilon(0.1));
    CHECK(quantile(sizes, 0.25) == Approx(8 * std::pow(8.0, 0.25)).epsilon(0.1));
    CHECK(quantile(sizes, 0.75) == Approx(8 * std::pow(8.0, 0.75)).epsilon(0.1));
}

TEST_CASE("scenes without rotation and with fixed sizes", "[render][scene]") {
    SceneSettings s;
    s.instances = 1000;
    s.rotate = false;
    s.min_size = s.max_size = 32;
    Scene sc = generate_scene(s, 1);
    REQUIRE(sc.instances.size() == 1000);
    for (const GlyphInstance& g : sc.instances) {
        CHECK(g.rotation == 0.0f);
        CHECK(g.texture == 0u);
        CHECK(g.size == Approx(32.0f));
    }
    s.instances = 0;
    CHECK(generate_scene(s, 1).instances.empty());
}

TEST_CASE("scene settings out of range are rejected", "[render][scene]") {
    const std::vector<std::pair<const char*, std::function<void(SceneSettings&)>>> bad = {
        {"min_size 0", [](SceneSettings& s) { s.min_size = 0; }},
        {"negative min_size", [](SceneSettings& s) { s.min_size = -1; }},
        {"max below min", [](SceneSettings& s) { s.max_size = s.min_size / 2; }},
        {"width 0", [](SceneSettings& s) { s.width = 0; }},
        {"width 20000", [](SceneSettings& s) { s.width = 20000; }},
        {"height 0", [](SceneSettings& s) { s.height = 0; }},
        {"NaN size", [](SceneSettings& s) { s.min_size = std::nanf(""); }},
    };
    for (const auto& [what, change] : bad) {
        INFO(what);
        SceneSettings s;
        change(s);
        try {
            generate_scene(s, 4);
            FAIL("accepted " << what);
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::InvalidArgument);
        }
    }
    try {
        generate_scene(SceneSettings{}, 0);
        FAIL("accepted 0 textures");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::InvalidArgument);
    }
}

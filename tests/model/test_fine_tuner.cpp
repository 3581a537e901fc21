// Feedback into the cache: texel_forward and texel_backward against their C++ twins, the twin
// against finite differences, and FineTuner steps that lower a texel loss, repeat bit for bit
// and leave the other models alone.
#include "support/assertions.hpp"
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/fine_tuner.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/model/train_reference.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/random.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <catch2/catch.hpp>

#include <cstring>

#include <algorithm>
#include <cmath>

using namespace noc;

namespace {

ModelConfig small_config() {
    ModelConfig c;
    c.hidden = 32;
    c.log2_table_size = 9; // hashed levels too
    return c;
}

// Models whose outputs cross 0 and 1 on a grid (the clamp open and saturated): a random model
// with its output layer scaled and shifted so that its 10th and 90th percentiles on the grid
// land at -0.2 and 1.2.
std::vector<float> model(const ModelConfig& c, std::uint64_t seed) {
    std::vector<float> m = test::random_model(c, seed, 0.5);
    const int n = 16;
    std::vector<double> out;
    for (int i = 0; i < n * n; ++i)
        out.push_back(ref_predict(c, m, {(i % n + 0.5) / n, (i / n + 0.5) / n}));
    std::sort(out.begin(), out.end());
    const double lo = out[n * n / 10], hi = out[n * n * 9 / 10];
    const double a = 1.4 / (hi - lo), b = -0.2 - a * lo;
    const std::size_t w = packed_layer_offset(c, c.hidden_layers);
    for (int j = 0; j < c.hidden; ++j)
        m[w + j] = static_cast<float>(a * m[w + j]);
    m[w + c.hidden] = static_cast<float>(a * m[w + c.hidden] + b);
    return m;
}

} // namespace

// texel_backward in both launch shapes (model/train_launch.hpp), split into launches where the
// device cuts loops short: each against the twin, and bit-identical to each other.
TEST_CASE("texel_forward and texel_backward match their C++ twins", "[model][feedback][portable]") {
    Runtime& rt = test::runtime();
    const ModelConfig c = small_config();
    const int size = 24;
    std::vector<std::vector<float>> models = {model(c, 1), model(c, 2)};
    FineTuner tuner(rt, c, models, size);
    tuner.forward();
    std::vector<float> tex = tuner.read_textures();
    SplitMix64 r(5);
    std::vector<float> dtex(2 * size * size);
    for (float& d : dtex)
        d = r.uniform() < 0.3 ? 0.0f : static_cast<float>(r.uniform() * 2 - 1);
    // A run of tiles without gradient, which both shapes skip.
    std::fill(dtex.begin() + 100, dtex.begin() + 180, 0.0f);
    cl::Buffer bd = upload(rt, dtex, "texel gradients");
    std::vector<TrainLaunchChoice> choices(4);
    choices[0].shape = TrainShape::Tile;
    choices[1].shape = TrainShape::WorkGroup;
    choices[2].shape = TrainShape::WorkGroup; // small groups and rounds, several launches
    choices[2].local = 7;
    choices[2].round = 8;
    choices[2].positions = 16;
    choices[3].shape = TrainShape::Tile;
    choices[3].positions = 20;
    for (std::uint32_t m = 0; m < 2; ++m) {
        INFO("model " << m);
        std::vector<double> want = reference_texel_forward(c, models[m], size);
        double worst = 0;
        int saturated = 0;
        for (int i = 0; i < size * size; ++i) {
            worst = test::worst_of(worst, std::fabs(tex[m * size * size + i] - want[i]));
            saturated += want[i] == 0.0 || want[i] == 1.0;
        }
        CHECK(worst <= 1e-5);
        CHECK(saturated > 0);
        CHECK(saturated < size * size);
        std::vector<float> d(dtex.begin() + m * size * size, dtex.begin() + (m + 1) * size * size);
        std::vector<double> g = reference_texel_backward(c, models[m], size, d);
        std::vector<float> first;
        for (const TrainLaunchChoice& ch : choices) {
            tuner.choose_backward_launch(ch);
            const TrainLaunchPlan& p = tuner.backward_plan(size);
            INFO(train_shape_name(p.shape) << " shape, " << p.local << " work-items, rounds of "
                                           << p.round << ", " << p.launches << " launches");
            CHECK(p.shape == *ch.shape);
            std::vector<float> got = tuner.gradient(bd, m);
            CHECK(test::max_relative_error(got, g) <= 1e-4);
            if (first.empty()) first = got;
            std::size_t differ = 0;
            for (std::size_t i = 0; i < got.size(); ++i)
                differ += std::memcmp(&got[i], &first[i], sizeof(float)) != 0;
            CHECK(differ == 0);
        }
    }
}

TEST_CASE("texel_backward's twin matches finite differences", "[model][feedback][portable]") {
    const ModelConfig c = small_config();
    const int size = 8;
    std::vector<float> m = model(c, 3);
    // Upstream gradients only where the output lies inside (0, 1), where the clamp is open.
    SplitMix64 r(6);
    std::vector<float> dtex(size * size, 0.0f);
    std::vector<Vec2> open;
    for (int i = 0; i < size * size; ++i) {
        Vec2 p = texel_centre(i % size, i / size, size);
        p = {p.x / size, p.y / size};
        double out = ref_predict(c, m, p);
        if (out > 0.05 && out < 0.95) {
            dtex[i] = static_cast<float>(r.uniform() * 2 - 1);
            open.push_back(p);
        }
    }
    REQUIRE(open.size() >= 4);
    std::vector<double> g = reference_texel_backward(c, m, size, dtex);
    auto loss = [&](const std::vector<float>& p) {
        std::vector<double> t = reference_texel_forward(c, p, size);
        double l = 0;
        for (int i = 0; i < size * size; ++i)
            l += dtex[i] * t[i];
        return l;
    };
    // A spread of parameters: grid features of several levels and weights of every layer. A
    // ReLU that switches inside ±e spoils a difference now and then: 95 % must agree.
    int checked = 0, agree = 0;
    for (std::size_t i = 0; i < m.size(); i += m.size() / 97 + 1) {
        const float e = 2e-4f;
        std::vector<float> a = m, b = m;
        a[i] += e;
        b[i] -= e;
        double fd = (loss(a) - loss(b)) / (double(a[i]) - b[i]);
        if (g[i] == 0 && fd == 0) continue;
        ++checked;
        bool ok = std::fabs(g[i] - fd) <= 1e-4 + 1e-2 * std::fabs(fd);
        agree += ok;
        if (!ok) WARN("parameter " << i << ": backward " << g[i] << ", finite difference " << fd);
    }
    CHECK(agree >= 0.95 * checked);
    CHECK(checked > 10);
}

TEST_CASE("FineTuner lowers a texel loss, repeats bit for bit, models stay apart",
          "[model][feedback][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    const ModelConfig c = small_config();
    const int size = 16;
    std::vector<std::vector<float>> models = {model(c, 7), model(c, 8)};
    // Pull model 0's texture towards a disc; model 1 gets no gradient.
    std::vector<float> target(size * size);
    for (int i = 0; i < size * size; ++i)
        target[i] = std::hypot(i % size - 7.5, i / size - 7.5) < 5 ? 1.0f : 0.0f;
    auto run = [&](int steps) {
        FineTuner t(rt, c, models, size);
        std::vector<double> losses;
        for (int s = 0; s < steps; ++s) {
            t.forward();
            std::vector<float> tex = t.read_textures();
            std::vector<float> d(2 * size * size, 0.0f);
            double l = 0;
            for (int i = 0; i < size * size; ++i) {
                double e = tex[i] - target[i];
                l += e * e;
                d[i] = static_cast<float>(2 * e / (size * size));
            }
            losses.push_back(l);
            t.step(upload(rt, d, "texel gradients"), 1e-2);
        }
        return std::make_tuple(losses, t.read_model(0), t.read_model(1));
    };
    auto [l1, m0, m1] = run(40);
    CHECK(l1.back() < 0.2 * l1.front());
    CHECK(m1 == models[1]); // no gradient, no change (Adam moves nothing without one)
    CHECK(m0 != models[0]);
    auto [l2, n0, n1] = run(40);
    CHECK(n0 == m0); // deterministic
    CHECK(l2 == l1);
}

// The Gaussian-splatting baseline's kernels against their C++ twin (forward and backward), the
// twin's backward against central finite differences of its forward loss, and the
// configuration's bounds.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/baseline/gaussian_reference.hpp"
#include "noc/baseline/gaussian_render.hpp"
#include "noc/model/model_config.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace noc;

namespace {

// Splats over [-2, size + 2]² (some hang over the edges), log scales across the bounds' inner
// range, any angle, opacities from faint to saturated (alpha clamped at kGaussianAlphaMax).
std::vector<float> random_splats(const GaussianConfig& c, int size, std::uint64_t seed,
                                 double logit_lo = -3, double logit_hi = 6) {
    SplitMix64 r(seed);
    const double lo = gaussian_log_min_scale(c) + 0.01, hi = gaussian_log_max_scale(c) - 0.01;
    std::vector<float> p(c.total_params());
    for (int i = 0; i < c.count; ++i) {
        float* g = &p[std::size_t(i) * kGaussianParams];
        g[0] = static_cast<float>(-2 + r.uniform() * (size + 4));
        g[1] = static_cast<float>(-2 + r.uniform() * (size + 4));
        g[2] = static_cast<float>(lo + r.uniform() * (hi - lo));
        g[3] = static_cast<float>(lo + r.uniform() * (hi - lo));
        g[4] = static_cast<float>(r.uniform() * 7 - 3.5);
        g[5] = static_cast<float>(logit_lo + r.uniform() * (logit_hi - logit_lo));
    }
    return p;
}

std::vector<double> to_double(const float* p, std::size_t n) {
    return {p, p + n};
}

std::vector<float> random_target(std::size_t n, std::uint64_t seed) {
    SplitMix64 r(seed);
    std::vector<float> t(n);
    for (float& v : t)
        v = static_cast<float>(r.uniform());
    return t;
}

// Three glyphs: random splats; splats all off the square or invisible (a blank render); a
// dense cluster that saturates the clamp.
GaussianModels test_models(int count, int size) {
    GaussianModels m;
    m.config.count = count;
    m.config.min_scale = 0.2;
    m.config.max_scale = 3.0;
    m.size = size;
    m.glyphs = 3;
    std::vector<float> a = random_splats(m.config, size, 11);
    std::vector<float> b = random_splats(m.config, size, 12, -20, -15);
    for (int i = 0; i < count / 2; ++i)
        b[std::size_t(i) * kGaussianParams] = float(-size); // off the square, opaque
    for (int i = 0; i < count / 2; ++i)
        b[std::size_t(i) * kGaussianParams + 5] = 8.0f;
    std::vector<float> c = random_splats(m.config, size, 13, 2, 8);
    const float mid = 0.5f * float(size);
    for (std::size_t i = 0; i < std::size_t(count); ++i) // all within a few texels of the centre
        for (std::size_t k = 0; k < 2; ++k) {
            float& x = c[i * kGaussianParams + k];
            x = mid + (x - mid) / 8;
        }
    m.params = a;
    m.params.insert(m.params.end(), b.begin(), b.end());
    m.params.insert(m.params.end(), c.begin(), c.end());
    return m;
}

} // namespace

TEST_CASE("gaussian splat forward kernel matches its C++ twin", "[baseline][gaussian][portable]") {
    struct Case {
        int count, size, w, h;
    };
    // Small tiles (<= 128) and large ones, non-square, sides that are not a tile multiple.
    for (Case c : {Case{64, 16, 40, 28}, Case{200, 32, 150, 170}, Case{1, 8, 9, 9}}) {
        INFO(c.count << " splats, " << c.size << " -> " << c.w << "x" << c.h);
        GaussianModels m = test_models(c.count, c.size);
        std::vector<std::vector<float>> got = render_gaussians(test::runtime(), m, c.w, c.h);
        REQUIRE(got.size() == 3);
        double worst = 0, lit = 0;
        for (std::uint32_t g = 0; g < 3; ++g) {
            std::vector<double> want = ref_gaussian_render(
                m.config,
                to_double(&m.params[g * m.config.total_params()], m.config.total_params()), c.size,
                c.w, c.h);
            REQUIRE(got[g].size() == want.size());
            for (std::size_t i = 0; i < want.size(); ++i) {
                worst = test::worst_of(worst, std::fabs(got[g][i] - want[i]));
                CHECK((got[g][i] >= 0 && got[g][i] <= 1));
                if (g == 1) CHECK(got[g][i] < 1e-6f); // nothing on the square
                lit = std::max(lit, want[i]);
            }
        }
        if (c.count > 1) CHECK(lit > 0.9); // the dense cluster saturates
        CHECK(worst <= 1e-5);
    }
}

TEST_CASE("gaussian splat backward kernel matches its C++ twin", "[baseline][gaussian][portable]") {
    const int w = 48, h = 40;
    GaussianModels m = test_models(96, 16);
    std::vector<std::vector<float>> targets;
    for (std::uint64_t g = 0; g < 3; ++g)
        targets.push_back(random_target(std::size_t(w) * h, 20 + g));
    std::vector<double> losses;
    std::vector<float> got = gaussian_gradients(test::runtime(), m, targets, w, h, 1.0, &losses);
    const std::size_t pp = m.config.total_params();
    for (std::uint32_t g = 0; g < 3; ++g) {
        INFO("glyph " << g);
        std::vector<double> p = to_double(&m.params[g * pp], pp), dpix;
        double loss = ref_gaussian_loss(ref_gaussian_render(m.config, p, m.size, w, h), targets[g],
                                        1.0, &dpix);
        std::vector<double> want = ref_gaussian_backward(m.config, p, m.size, w, h, dpix);
        CHECK(std::fabs(losses[g] - loss) <= 1e-5 * loss);
        std::vector<float> mine(got.begin() + g * pp, got.begin() + (g + 1) * pp);
        if (g == 1) { // faint splats only: gradients near zero, compared absolutely
            double worst = 0;
            for (std::size_t i = 0; i < pp; ++i)
                worst = test::worst_of(worst, std::fabs(mine[i] - want[i]));
            CHECK(worst < 1e-9);
            continue;
        }
        CHECK(test::max_relative_error(mine, want) <= 2e-5);
    }
}

TEST_CASE("gaussian twin backward matches finite differences", "[baseline][gaussian][portable]") {
    GaussianConfig c;
    c.count = 24;
    c.min_scale = 0.2;
    c.max_scale = 3.0;
    const int size = 12, w = 30, h = 26;
    std::vector<float> pf = random_splats(c, size, 5, -2, 3);
    std::vector<double> p = to_double(pf.data(), pf.size()), dpix;
    std::vector<float> target = random_target(std::size_t(w) * h, 6);
    ref_gaussian_loss(ref_gaussian_render(c, p, size, w, h), target, 0.3, &dpix);
    std::vector<double> grad = ref_gaussian_backward(c, p, size, w, h, dpix);
    const double eps = 1e-6;
    double worst = 0, largest = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        std::vector<double> a = p, b = p;
        a[i] += eps;
        b[i] -= eps;
        double fd =
            (ref_gaussian_loss(ref_gaussian_render(c, a, size, w, h), target, 0.3, nullptr) -
             ref_gaussian_loss(ref_gaussian_render(c, b, size, w, h), target, 0.3, nullptr)) /
            (2 * eps);
        worst = test::worst_of(worst, std::fabs(fd - grad[i]));
        largest = std::max(largest, std::fabs(grad[i]));
    }
    INFO("worst " << worst << " of " << largest);
    CHECK(largest > 1e-3);
    CHECK(worst <= 1e-6 * largest);

    // A log scale at its bound still passes the gradient (so Adam can bring it back), one past
    // it does not.
    std::vector<double> q = p;
    q[2] = gaussian_log_min_scale(c);
    q[3] = gaussian_log_max_scale(c) + 0.5;
    std::vector<double> gq = ref_gaussian_backward(c, q, size, w, h, dpix);
    CHECK(gq[3] == 0.0);
    CHECK(gq[2] != 0.0);
}

TEST_CASE("gaussian configuration and settings are bounded", "[baseline][gaussian]") {
    // The default count matches the NOC's parameter budget.
    const std::uint32_t noc_params = ModelConfig{}.total_params();
    GaussianConfig d;
    CHECK(matching_budget(noc_params).count == d.count);
    CHECK(std::abs(int(d.total_params()) - int(noc_params)) <= kGaussianParams / 2);
    CHECK(matching_budget(6).count == 1);
    CHECK(matching_budget(14).count == 2); // 12 is nearer than 18
    CHECK(matching_budget(15).count == 2); // a tie goes to the smaller
    CHECK(matching_budget(16).count == 3);
    CHECK(test::error_kind_of([] { matching_budget(0); }) == ErrorKind::InvalidArgument);
    CHECK(test::error_kind_of([] { matching_budget(4000000000u); }) == ErrorKind::InvalidArgument);
    d.validate();
    GaussianSettings{}.validate();

    auto refuses = [](auto make, const char* name) {
        INFO(name);
        try {
            make();
            FAIL("accepted");
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::InvalidArgument);
            CHECK(std::string(e.what()).find(name) != std::string::npos);
        }
    };
    auto config = [](auto edit) {
        return [edit] {
            GaussianConfig c;
            edit(c);
            c.validate();
        };
    };
    auto settings = [](auto edit) {
        return [edit] {
            GaussianSettings s;
            edit(s);
            s.validate();
        };
    };
    refuses(config([](GaussianConfig& c) { c.count = 0; }), "count");
    refuses(config([](GaussianConfig& c) { c.count = kMaxGaussians + 1; }), "count");
    refuses(config([](GaussianConfig& c) { c.min_scale = 0; }), "min_scale");
    refuses(config([](GaussianConfig& c) { c.min_scale = NAN; }), "min_scale");
    refuses(config([](GaussianConfig& c) { c.max_scale = 0.05; }), "max_scale");
    refuses(config([](GaussianConfig& c) { c.max_scale = 1000; }), "max_scale");
    refuses(settings([](GaussianSettings& s) { s.iterations = 0; }), "iterations");
    refuses(settings([](GaussianSettings& s) { s.iterations = 2000000; }), "iterations");
    refuses(settings([](GaussianSettings& s) { s.lr = -1; }), "lr");
    refuses(settings([](GaussianSettings& s) { s.lr = INFINITY; }), "lr");
    refuses(settings([](GaussianSettings& s) { s.lr_final = 2; }), "lr_final");
    refuses(settings([](GaussianSettings& s) { s.adam.beta1 = 1; }), "Adam");
    refuses(settings([](GaussianSettings& s) { s.adam.eps = 0; }), "Adam");
    refuses(settings([](GaussianSettings& s) { s.huber_beta = 0; }), "huber_beta");
    refuses(settings([](GaussianSettings& s) { s.train_size = 4; }), "train_size");
    refuses(settings([](GaussianSettings& s) { s.train_size = 5000; }), "train_size");
    refuses(settings([](GaussianSettings& s) { s.subrows = 0; }), "subrows");
    refuses(settings([](GaussianSettings& s) { s.init_scale = 0; }), "init_scale");
    refuses(settings([](GaussianSettings& s) { s.init_opacity = 1; }), "init_opacity");
    refuses(settings([](GaussianSettings& s) { s.report_every = 0; }), "report_every");

    // Models that do not fit their configuration, or hold a NaN, are refused before any launch.
    GaussianModels m = test_models(8, 16);
    m.params.pop_back();
    CHECK(test::error_kind_of([&] { render_gaussians(test::runtime(), m, 16, 16); }) ==
          ErrorKind::InvalidArgument);
    m = test_models(8, 16);
    m.params[3] = NAN;
    CHECK(test::error_kind_of([&] { render_gaussians(test::runtime(), m, 16, 16); }) ==
          ErrorKind::InvalidArgument);
    m = test_models(8, 16);
    CHECK(test::error_kind_of([&] { render_gaussians(test::runtime(), m, 0, 16); }) ==
          ErrorKind::InvalidArgument);
    CHECK(test::error_kind_of([&] { render_gaussians(test::runtime(), m, 16, 5000); }) ==
          ErrorKind::InvalidArgument);
}

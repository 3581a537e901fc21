// Every model kernel against its C++ twin, and the twin's backward pass against central
// finite differences.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/adam_state.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_init.hpp"
#include "noc/model/model_program.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/runtime/device_memory.hpp"
#include "support/random_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

struct Fixture {
    ModelConfig config;
    CacheBufferLayout layout;  // 2 models; tests use model 1 so offsets matter
    std::vector<float> params; // in layout
    std::vector<float> model;  // model 1, packed
    cl::Program program;

    explicit Fixture(ModelConfig c) : config(c), layout(c, 2) {
        params.assign(layout.total_floats(), 0.0f);
        std::vector<float> m0 = init_model(c, 1);
        // Grid features large enough that the network's inputs matter.
        model = test::random_model(c, 2);
        layout.scatter_model(0, m0, params);
        layout.scatter_model(1, model, params);
        program =
            test::test_program({"model/smooth_l1.cl", "model/vector_sum.cl", "model/model.cl"},
                               {"model/model_test_kernels.cl"}, model_build_options(c));
    }
    Kernel kernel(const char* name) { return Kernel(test::runtime(), program, name); }
    template <typename T> cl::Buffer buffer(const std::vector<T>& v, Access a = Access::ReadOnly) {
        return upload(test::runtime(), v, "test input", a);
    }
    cl::Buffer output(std::size_t bytes) {
        return device_buffer(test::runtime(), bytes, "test output", Access::WriteOnly);
    }
    template <typename T> std::vector<T> read(const cl::Buffer& b, std::size_t n) {
        return download<T>(test::runtime(), b, n, "test output");
    }
};

std::vector<float> random_positions(int n, unsigned seed) {
    SplitMix64 r(seed);
    std::vector<float> p(2 * static_cast<std::size_t>(n));
    for (float& v : p)
        v = static_cast<float>(r.uniform());
    return p;
}

double rel(double a, double b) {
    return std::fabs(a - b) / std::max(1.0, std::fabs(b));
}

ModelConfig hashed_config() {
    ModelConfig c;
    c.log2_table_size = 9; // levels 1-3 hashed
    return c;
}

// A narrower, deeper MLP: two float16 vectors per layer and two hidden-to-hidden layers.
ModelConfig deep_config() {
    ModelConfig c;
    c.hidden = 32;
    c.hidden_layers = 3;
    return c;
}

// Three features per level: the kernels' generic (non-float2) encoding path.
ModelConfig wide_config() {
    ModelConfig c;
    c.features = 3;
    return c;
}

} // namespace

TEST_CASE("encoding kernel matches the reference (dense and hashed)", "[model][kernel][portable]") {
    for (ModelConfig c : {ModelConfig{}, hashed_config(), wide_config()}) {
        Fixture f(c);
        const int n = 512;
        std::vector<float> pos = random_positions(n, 4);
        pos[0] = 0.0f, pos[1] = 1.0f, pos[2] = 1.0f, pos[3] = 0.5f; // edges of the square
        cl::Buffer bp = f.buffer(f.params), bd = f.buffer(f.layout.directory()),
                   bpos = f.buffer(pos);
        cl::Buffer benc = f.output(std::size_t(n) * c.inputs() * 4);
        f.kernel("test_encode")
            .launch(cl::NDRange(n), cl::NullRange, bp, bd, cl_uint(1), bpos, cl_uint(n), benc);
        std::vector<float> enc = f.read<float>(benc, std::size_t(n) * c.inputs());
        double worst = 0;
        for (int i = 0; i < n; ++i) {
            std::vector<double> r = ref_encode(c, f.model, {pos[2 * i], pos[2 * i + 1]});
            for (int k2 = 0; k2 < c.inputs(); ++k2)
                worst = test::worst_of(worst, rel(enc[std::size_t(i) * c.inputs() + k2], r[k2]));
        }
        CHECK(worst <= 1e-5);
    }
}

TEST_CASE("encoding backward kernel scatters like the reference", "[model][kernel][portable]") {
    for (ModelConfig c : {ModelConfig{}, hashed_config(), wide_config()}) {
        Fixture f(c);
        CacheBufferLayout g1(c, 1);
        const int n = 300;
        std::vector<float> pos = random_positions(n, 5);
        std::vector<float> denc(std::size_t(n) * c.inputs());
        SplitMix64 r(6);
        for (float& v : denc)
            v = static_cast<float>(2 * r.uniform() - 1);
        std::vector<float> zero(g1.total_floats(), 0.0f);
        cl::Buffer bg = f.buffer(zero, Access::ReadWrite), bgd = f.buffer(g1.directory()),
                   bpos = f.buffer(pos), bde = f.buffer(denc);
        f.kernel("test_encode_backward")
            .launch(cl::NDRange(1), cl::NullRange, bg, bgd, bpos, bde, cl_uint(n));
        std::vector<float> got = g1.gather_model(0, f.read<float>(bg, g1.total_floats()));
        std::vector<double> want(c.total_params(), 0.0);
        for (int i = 0; i < n; ++i) {
            std::vector<double> d(denc.begin() + i * c.inputs(),
                                  denc.begin() + (i + 1) * c.inputs());
            ref_encode_backward(c, {pos[2 * i], pos[2 * i + 1]}, d, want);
        }
        double worst = 0;
        for (std::size_t i = 0; i < packed_grid_offset(c, c.levels); ++i)
            worst = test::worst_of(worst, rel(got[i], want[i]));
        CHECK(worst <= 1e-5);
    }
}

TEST_CASE("MLP forward and backward kernels match the reference", "[model][kernel][portable]") {
    for (ModelConfig c : {ModelConfig{}, deep_config()}) {
        Fixture f(c);
        const int tiles = 16, n = tiles * NOC_TILE;
        SplitMix64 r(8);
        std::vector<float> x(std::size_t(n) * c.inputs()), dy(n);
        for (float& v : x)
            v = static_cast<float>(2 * r.uniform() - 1);
        for (float& v : dy)
            v = static_cast<float>(2 * r.uniform() - 1);
        cl::Buffer bp = f.buffer(f.params), bd = f.buffer(f.layout.directory()), bx = f.buffer(x),
                   bdy = f.buffer(dy);
        cl::Buffer by = f.output(std::size_t(n) * 4), bdx = f.output(x.size() * 4);
        f.kernel("test_mlp_forward")
            .launch(cl::NDRange(tiles), cl::NDRange(1), bp, bd, cl_uint(1), bx, by);
        std::vector<float> y = f.read<float>(by, n);

        CacheBufferLayout g1(c, 1);
        std::vector<float> zero(g1.total_floats(), 0.0f);
        cl::Buffer bg = f.buffer(zero, Access::ReadWrite), bgd = f.buffer(g1.directory());
        cl::Buffer bpt = f.buffer(f.layout.transposed_weights(f.params));
        // One launch per tile: a work-item running all 16 loops past the 65535 iterations
        // llvmpipe completes (src/noc/runtime/loop_limit.hpp).
        Kernel back = f.kernel("test_mlp_backward");
        for (int t = 0; t < tiles; ++t)
            back.launch(cl::NDRange(1), cl::NullRange, bp, bpt, bd, cl_uint(1), bg, bgd, bx, bdy,
                        cl_uint(t), cl_uint(1), bdx);
        std::vector<float> dx = f.read<float>(bdx, x.size());
        std::vector<float> grad = g1.gather_model(0, f.read<float>(bg, g1.total_floats()));

        std::vector<double> want(c.total_params(), 0.0);
        double wf = 0, wdx = 0;
        for (int i = 0; i < n; ++i) {
            std::vector<double> xi(x.begin() + i * c.inputs(), x.begin() + (i + 1) * c.inputs());
            MlpTrace tr;
            double out = ref_mlp_forward(c, f.model, xi, &tr);
            wf = test::worst_of(wf, rel(y[i], out));
            std::vector<double> d = ref_mlp_backward(c, f.model, xi, tr, dy[i], want);
            for (int k = 0; k < c.inputs(); ++k)
                wdx = test::worst_of(wdx, rel(dx[std::size_t(i) * c.inputs() + k], d[k]));
        }
        double wg = 0;
        for (std::size_t i = packed_layer_offset(c, 0); i < c.total_params(); ++i)
            wg = test::worst_of(wg, rel(grad[i], want[i]));
        CHECK(wf <= 1e-5);
        CHECK(wdx <= 1e-5);
        CHECK(wg <= 1e-5);
    }
}

TEST_CASE("reference backward pass matches central finite differences",
          "[model][gradient][portable]") {
    for (ModelConfig c : {ModelConfig{}, hashed_config()}) {
        std::vector<float> p = test::random_model(c, 11);
        SplitMix64 r(12);
        std::vector<Vec2> pts;
        std::vector<double> targets;
        for (int i = 0; i < 8; ++i) {
            pts.push_back({r.uniform(), r.uniform()});
            targets.push_back(r.uniform());
        }
        const double beta = 0.1;
        auto loss = [&](const std::vector<float>& q) {
            double s = 0, g;
            for (std::size_t i = 0; i < pts.size(); ++i)
                s += ref_smooth_l1(ref_predict(c, q, pts[i]) - targets[i], beta, &g);
            return s;
        };
        std::vector<double> grad(c.total_params(), 0.0);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            std::vector<double> x = ref_encode(c, p, pts[i]);
            MlpTrace tr;
            double g;
            ref_smooth_l1(ref_mlp_forward(c, p, x, &tr) - targets[i], beta, &g);
            ref_encode_backward(c, pts[i], ref_mlp_backward(c, p, x, tr, g, grad), grad);
        }
        // Parameters touched by the samples: every weight and bias, and the grid vertices
        // around the sample points (found from the analytic gradient).
        std::vector<std::size_t> check;
        for (std::size_t i = 0; i < packed_grid_offset(c, c.levels); ++i)
            if (grad[i] != 0 && check.size() < 40) check.push_back(i);
        for (int l = 0; l < c.layer_count(); ++l) {
            std::size_t o = packed_layer_offset(c, l);
            std::size_t wcount = std::size_t(c.layer_in(l)) * c.layer_out(l);
            for (std::size_t k = 0; k < 12; ++k)
                check.push_back(o + (k * 37) % wcount); // weights
            for (int k = 0; k < std::min(4, c.layer_out(l)); ++k)
                check.push_back(o + wcount + k); // biases
        }
        int bad = 0;
        for (std::size_t i : check) {
            std::vector<float> a = p, b = p;
            float h = 1e-3f * std::max(1.0f, std::fabs(p[i]));
            a[i] += h;
            b[i] -= h;
            double fd = (loss(a) - loss(b)) / (double(a[i]) - double(b[i]));
            double tol = 1e-4 * std::max(1.0, std::fabs(grad[i])) + 1e-6;
            if (std::fabs(fd - grad[i]) > tol) {
                ++bad;
                WARN("param " << i << ": analytic " << grad[i] << ", finite difference " << fd);
            }
        }
        CHECK(check.size() > 50);
        CHECK(bad == 0);
    }
}

TEST_CASE("smooth L1 kernel matches the reference", "[model][kernel][portable]") {
    Fixture f{ModelConfig{}};
    std::vector<float> e = {-2.0f, -0.3f, -0.05f, 0.0f, 0.01f, 0.099f, 0.1f, 0.5f, 3.0f};
    const float beta = 0.1f;
    cl::Buffer be = f.buffer(e), bl = f.output(e.size() * 4), bgr = f.output(e.size() * 4);
    f.kernel("test_smooth_l1")
        .launch(cl::NDRange(e.size()), cl::NullRange, be, beta, cl_uint(e.size()), bl, bgr);
    std::vector<float> l = f.read<float>(bl, e.size()), g = f.read<float>(bgr, e.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
        double rg;
        double rl = ref_smooth_l1(e[i], beta, &rg);
        CHECK(l[i] == Approx(rl).epsilon(1e-6).margin(1e-9));
        CHECK(g[i] == Approx(rg).epsilon(1e-6));
    }
    double gr;
    CHECK(ref_smooth_l1(0.05, 0.1, &gr) == Approx(0.5 * 0.0025 / 0.1));
    CHECK(gr == Approx(0.5));
    CHECK(ref_smooth_l1(-1.0, 0.1, &gr) == Approx(0.95));
    CHECK(gr == -1.0);
}

TEST_CASE("one Adam step matches the reference", "[model][kernel][adam][portable]") {
    for (ModelConfig c : {ModelConfig{}, deep_config()}) {
        const std::uint32_t G = 3;
        CacheBufferLayout layout(c, G), glayout(c, G * NOC_CHUNKS);
        SplitMix64 r(21);
        std::vector<float> P(layout.total_floats(), 0.0f), M(P.size(), 0.0f), V(P.size(), 0.0f);
        std::vector<float> Gr(glayout.total_floats(), 0.0f);
        std::vector<std::vector<float>> p(G), m(G), v(G);
        std::vector<std::vector<double>> grad(G);
        for (std::uint32_t g = 0; g < G; ++g) {
            p[g] = init_model(c, g);
            m[g].resize(p[g].size());
            v[g].resize(p[g].size());
            for (float& x : m[g])
                x = static_cast<float>(0.01 * (2 * r.uniform() - 1));
            for (float& x : v[g])
                x = static_cast<float>(1e-4 * r.uniform());
            grad[g].assign(p[g].size(), 0.0);
            layout.scatter_model(g, p[g], P);
            layout.scatter_model(g, m[g], M);
            layout.scatter_model(g, v[g], V);
            // Split each gradient over the chunks at random: the kernel must sum them.
            for (int k = 0; k < NOC_CHUNKS; ++k) {
                std::vector<float> part(p[g].size());
                for (std::size_t i = 0; i < part.size(); ++i) {
                    part[i] = static_cast<float>(0.1 * (2 * r.uniform() - 1));
                    grad[g][i] += part[i];
                }
                glayout.scatter_model(g * NOC_CHUNKS + k, part, Gr);
            }
        }
        Runtime& rt = test::runtime();
        auto rw = [&](std::vector<float>& x) {
            return upload(rt, x, "Adam state", Access::ReadWrite);
        };
        std::vector<std::uint32_t> dir = layout.directory(), gdir = glayout.directory();
        std::vector<float> PT = layout.transposed_weights(P);
        cl::Buffer bp = rw(P), bpt = rw(PT), bm = rw(M), bv = rw(V), bg = rw(Gr);
        cl::Buffer bd = upload(rt, dir, "directory"), bgd = upload(rt, gdir, "directory");
        const int t = 3;
        const double lr = 1e-2;
        AdamSettings s;
        Kernel(rt, training_program(rt, c), "adam_step")
            .launch(cl::NDRange(P.size()), cl::NullRange, bp, bpt, bm, bv, bg, bd, bgd,
                    cl_uint(dir.size() / 3), cl_uint(G), adam_step_scalars(s, t, lr));
        P = download<float>(rt, bp, P.size(), "P");
        M = download<float>(rt, bm, M.size(), "M");
        V = download<float>(rt, bv, V.size(), "V");
        Gr = download<float>(rt, bg, Gr.size(), "Gr");
        PT = download<float>(rt, bpt, PT.size(), "PT");
        // The transposed copy the backward pass reads follows the update exactly.
        std::vector<float> want_pt = layout.transposed_weights(P);
        std::size_t pt_mismatches = 0;
        for (std::size_t i = 0; i < PT.size(); ++i)
            pt_mismatches += PT[i] != want_pt[i];
        CHECK(pt_mismatches == 0);
        double wp = 0, wm = 0, wv = 0;
        for (std::uint32_t g = 0; g < G; ++g) {
            std::vector<float> pp = p[g], mm = m[g], vv = v[g];
            ref_adam_step(pp, mm, vv, grad[g], lr, t, s);
            std::vector<float> kp = layout.gather_model(g, P), km = layout.gather_model(g, M),
                               kv = layout.gather_model(g, V);
            for (std::size_t i = 0; i < pp.size(); ++i) {
                wp = test::worst_of(wp,
                                    std::fabs(double(kp[i]) - pp[i]) / lr); // relative to the step
                wm = test::worst_of(wm, rel(km[i], mm[i]));
                wv = test::worst_of(wv, rel(kv[i], vv[i]));
            }
        }
        CHECK(wp <= 1e-5);
        CHECK(wm <= 1e-6);
        CHECK(wv <= 1e-6);
        for (float x : Gr)
            REQUIRE(x == 0.0f); // partials are cleared for the next step
    }
}

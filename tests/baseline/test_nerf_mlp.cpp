// The NeRF-MLP baseline: each kernel against its C++ twin, the twin's backward pass against
// central finite differences, the training step against its twin, and training that learns.
#include "support/assertions.hpp"
#include "support/launch_choices.hpp"
#include "support/test_helpers.hpp"

#include "noc/baseline/nerf_reference.hpp"
#include "noc/baseline/nerf_render.hpp"
#include "noc/baseline/nerf_scene.hpp"
#include "noc/baseline/nerf_train_launch.hpp"
#include "noc/baseline/nerf_trainer.hpp"
#include "noc/baseline/scene_opacity_reference.hpp"
#include "noc/eval/metrics.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/model/adam_state.hpp"
#include "noc/model/model_config.hpp"
#include "noc/model/model_init.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/render/scene.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/loop_limit.hpp"
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

namespace {

// Two models back to back; the tests use model 1 so its offset matters.
struct NerfFixture {
    NerfConfig config;
    std::vector<float> params, model;
    cl::Program program;

    explicit NerfFixture(NerfConfig c) : config(c) {
        std::vector<float> m0 = nerf_init(c, 1);
        model = nerf_init(c, 2);
        // Biases away from zero, so every layer's bias matters.
        SplitMix64 r(3);
        for (int l = 0; l < c.layer_count(); ++l)
            for (int j = 0; j < c.layer_out(l); ++j)
                model[c.layer_offset(l) + std::uint32_t(c.layer_in(l) * c.layer_out(l) + j)] +=
                    static_cast<float>(0.2 * r.uniform() - 0.1);
        params = m0;
        params.insert(params.end(), model.begin(), model.end());
        program = test::test_program({"model/vector_sum.cl", "baseline/nerf.cl"},
                                     {"baseline/nerf_test_kernels.cl"}, c.to_defines());
    }
};

std::vector<float> random_positions(int n, unsigned seed) {
    SplitMix64 r(seed);
    std::vector<float> p(2 * static_cast<std::size_t>(n));
    for (float& v : p)
        v = static_cast<float>(r.uniform());
    return p;
}

// A shallower model without a skip layer, and one whose skip layer is the last hidden layer.
NerfConfig plain_config() {
    NerfConfig c;
    c.hidden = 32;
    c.hidden_layers = 2;
    c.skip = 0;
    c.frequencies = 4;
    return c;
}

// Eight octaves (the encoding's float error grows with them), the skip at the last layer.
NerfConfig late_skip_config() {
    NerfConfig c;
    c.frequencies = 8;
    c.hidden_layers = 3;
    c.skip = 2;
    return c;
}

} // namespace

TEST_CASE("NeRF-MLP configuration: sizes and bad values", "[baseline][nerf]") {
    NerfConfig c;
    CHECK(c.inputs() == 18);
    CHECK(c.layer_in(2) == 64 + 18); // the skip layer
    CHECK(c.total_params() ==
          (18 * 64 + 64) + (64 * 64 + 64) + (82 * 64 + 64) + (64 * 64 + 64) + (64 + 1));
    // Within 15% of the NOC's parameter count, the budget the comparison holds fixed.
    double ratio = double(c.total_params()) / ModelConfig{}.total_params();
    CHECK(ratio > 0.85);
    CHECK(ratio < 1.15);
    for (auto [bad, what] : std::vector<std::pair<NerfConfig, const char*>>{{[] {
                                                                                 NerfConfig b;
                                                                                 b.hidden = 40;
                                                                                 return b;
                                                                             }(),
                                                                             "hidden width"},
                                                                            {[] {
                                                                                 NerfConfig b;
                                                                                 b.frequencies = 17;
                                                                                 return b;
                                                                             }(),
                                                                             "frequencies"},
                                                                            {[] {
                                                                                 NerfConfig b;
                                                                                 b.skip = 4;
                                                                                 return b;
                                                                             }(),
                                                                             "skip layer"},
                                                                            {[] {
                                                                                 NerfConfig b;
                                                                                 b.hidden_layers =
                                                                                     0;
                                                                                 return b;
                                                                             }(),
                                                                             "hidden layers"}}) {
        try {
            bad.validate();
            FAIL("accepted a bad " << what);
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::InvalidArgument);
            CHECK_THAT(e.what(), Catch::Contains(what));
        }
    }
}

TEST_CASE("NeRF-MLP twin: backward matches central finite differences",
          "[baseline][nerf][portable]") {
    for (NerfConfig c : {NerfConfig{}, plain_config(), late_skip_config()}) {
        NerfFixture f(c);
        std::vector<float> pos = random_positions(6, 7);
        std::vector<double> dout = {0.7, -1.3, 0.4, 1.1, -0.6, 0.9};
        auto loss = [&](const std::vector<float>& m) {
            double s = 0;
            for (int i = 0; i < 6; ++i)
                s += dout[i] * nerf_forward_reference(c, m, pos[2 * i], pos[2 * i + 1]).out;
            return s;
        };
        std::vector<double> grad(c.total_params(), 0.0);
        for (int i = 0; i < 6; ++i)
            nerf_backward_reference(c, f.model,
                                    nerf_forward_reference(c, f.model, pos[2 * i], pos[2 * i + 1]),
                                    dout[i], grad);
        // Every layer's weights and biases, sampled.
        SplitMix64 r(8);
        int checked = 0, off = 0;
        for (int n = 0; n < 300; ++n) {
            std::uint32_t i = static_cast<std::uint32_t>(r.next() % c.total_params());
            std::vector<float> plus = f.model, minus = f.model;
            plus[i] += 1e-3f;
            minus[i] -= 1e-3f;
            double fd = (loss(plus) - loss(minus)) / (double(plus[i]) - double(minus[i]));
            ++checked;
            if (std::fabs(fd - grad[i]) > 1e-4 + 1e-3 * std::fabs(grad[i])) ++off;
        }
        // A ReLU kink inside the step can spoil a difference; nothing more.
        CHECK(off <= checked / 50);
    }
}

TEST_CASE("NeRF-MLP kernels: encoding, forward and backward match the twin",
          "[baseline][nerf][kernel]") {
    Runtime& rt = test::runtime();
    for (NerfConfig c : {NerfConfig{}, plain_config(), late_skip_config()}) {
        NerfFixture f(c);
        const int tiles = 12, n = tiles * NOC_TILE;
        std::vector<float> pos = random_positions(n, 9);
        pos[0] = 0.0f, pos[1] = 1.0f; // corners of the square
        std::vector<float> dout(n);
        SplitMix64 r(10);
        for (float& d : dout)
            d = static_cast<float>(2 * r.uniform() - 1);
        cl::Buffer bp = upload(rt, f.params, "test"), bpos = upload(rt, pos, "test"),
                   bd = upload(rt, dout, "test");
        cl::Buffer benc = device_buffer(rt, std::size_t(n) * c.inputs() * 4, "test");
        cl::Buffer bout = device_buffer(rt, std::size_t(n) * 4, "test");
        Kernel(rt, f.program, "test_nerf_forward")
            .launch(cl::NDRange(tiles), cl::NullRange, bp, cl_uint(1), bpos, benc, bout);
        std::vector<float> enc = download<float>(rt, benc, std::size_t(n) * c.inputs(), "test");
        std::vector<float> out = download<float>(rt, bout, n, "test");
        std::vector<double> want_enc, want_out;
        std::vector<double> want_grad(c.total_params(), 0.0);
        for (int i = 0; i < n; ++i) {
            NerfTrace t = nerf_forward_reference(c, f.model, pos[2 * i], pos[2 * i + 1]);
            want_enc.insert(want_enc.end(), t.encoding.begin(), t.encoding.end());
            want_out.push_back(t.out);
            nerf_backward_reference(c, f.model, t, dout[i], want_grad);
        }
        // Arguments up to 2^7 pi in float: a few 1e-5 of a period.
        CHECK(test::max_relative_error(enc, want_enc) <= 1e-4);
        CHECK(test::max_relative_error(out, want_out) <= 1e-4);
        std::vector<float> zero(c.total_params(), 0.0f);
        cl::Buffer bg = upload(rt, zero, "test", Access::ReadWrite);
        // One launch per tile: a work-item running all 12 loops past the 65535 iterations
        // llvmpipe completes (src/noc/runtime/loop_limit.hpp).
        Kernel back(rt, f.program, "test_nerf_backward");
        for (int t = 0; t < tiles; ++t)
            back.launch(cl::NDRange(1), cl::NullRange, bp, cl_uint(1), bpos, bd, cl_uint(t),
                        cl_uint(1), bg);
        std::vector<float> grad = download<float>(rt, bg, c.total_params(), "test");
        // Per layer, relative to the layer's largest gradient.
        for (int l = 0; l < c.layer_count(); ++l) {
            auto b = grad.begin() + c.layer_offset(l), e = b + c.layer_params(l);
            auto wb = want_grad.begin() + c.layer_offset(l), we = wb + c.layer_params(l);
            INFO("layer " << l);
            CHECK(test::max_relative_error(std::vector<float>(b, e), std::vector<double>(wb, we)) <=
                  1e-4);
        }
    }
}

namespace {

// One training step of two glyphs of synthetic samples (sections of different sizes) and a
// third without samples, launched as `choice` says.
struct NerfStepCase {
    static constexpr std::uint32_t nc = 150, nn = 70, nb = 40, G = 3;
    static constexpr std::uint32_t batch = 256, step = 5, take_c = 180, take_n = 40;
    std::vector<float> samples;
    std::vector<std::uint32_t> info = {0, nc, nn, nb, nc + nn + nb, nc, nn, nb, 0, 0, 0, 0};
    std::vector<std::uint32_t> seeds = {0x1234u, 0xBEEF01u, 0x77u};

    NerfStepCase() {
        SplitMix64 r(11);
        for (int g = 0; g < 2; ++g)
            for (std::uint32_t i = 0; i < nc + nn + nb; ++i)
                samples.insert(samples.end(),
                               {float(r.uniform()), float(r.uniform()), float(r.uniform()), 0.0f});
    }
};

struct NerfStepResult {
    TrainLaunchPlan plan;
    std::vector<float> grads, losses;
};

NerfStepResult run_nerf_step(Runtime& rt, const NerfFixture& f, const cl::Program& prog,
                             const NerfStepCase& k, const TrainLaunchChoice& choice) {
    const std::uint32_t P = f.config.total_params();
    std::vector<float> params = f.params;
    params.insert(params.end(), f.model.begin(), f.model.end());
    // Gradient blocks start non-zero: the kernels add to what is there.
    std::vector<float> start(std::size_t(k.G) * NOC_CHUNKS * P);
    SplitMix64 r(5);
    for (float& v : start)
        v = float(0.01 * r.uniform());
    NerfStepBuffers b;
    b.params = upload(rt, params, "test");
    b.gradients = upload(rt, start, "test", Access::ReadWrite);
    b.pool = upload(rt, k.samples, "test");
    b.glyphs = upload(rt, glyph_step_info(k.info, {}, k.seeds), "test");
    b.losses = device_buffer(rt, std::size_t(k.G) * NOC_CHUNKS * 4, "test");
    NerfStepLauncher launcher(rt, prog, f.config, int(k.batch), choice);
    NocTrainStep st{};
    st.step = k.step;
    st.take_centres = k.take_c;
    st.take_near = k.take_n;
    st.huber_beta = 1.0f;
    launcher.run(b, k.G, st);
    NerfStepResult out;
    out.plan = launcher.plan();
    out.grads = download<float>(rt, b.gradients, start.size(), "test");
    for (std::size_t i = 0; i < start.size(); ++i)
        out.grads[i] -= start[i];
    out.losses = download<float>(rt, b.losses, std::size_t(k.G) * NOC_CHUNKS, "test");
    return out;
}

} // namespace

// Both launch shapes, each as the device's launch table and loop limit shape it.
TEST_CASE("NeRF-MLP training step: the kernel's loss and gradient match the twin",
          "[baseline][nerf][kernel][train][portable]") {
    Runtime& rt = test::runtime();
    NerfConfig c;
    NerfStepCase k;
    NerfFixture f(c);
    const std::uint32_t P = c.total_params();
    cl::Program prog = nerf_training_program(rt, c);
    std::vector<float> own(k.samples.begin() + 4 * (k.nc + k.nn + k.nb), k.samples.end());
    TrainStepReference want = nerf_train_step_reference(
        c, f.model, own, k.nc, k.nn, k.nb, k.seeds[1], k.step, k.batch, 1.0, k.take_c, k.take_n);
    for (TrainShape shape : {TrainShape::Tile, TrainShape::WorkGroup}) {
        TrainLaunchChoice choice;
        choice.shape = shape;
        NerfStepResult got = run_nerf_step(rt, f, prog, k, choice);
        INFO(train_shape_name(shape) << " shape, " << got.plan.launches << " launches");
        REQUIRE(got.plan.shape == shape);
        std::vector<float> sum(P, 0.0f);
        double got_loss = 0;
        for (std::uint32_t q = 0; q < NOC_CHUNKS; ++q) {
            got_loss += got.losses[NOC_CHUNKS + q];
            for (std::uint32_t j = 0; j < P; ++j)
                sum[j] += got.grads[(std::size_t(NOC_CHUNKS) + q) * P + j];
        }
        CHECK(got_loss == Approx(want.loss).epsilon(1e-4));
        CHECK(test::max_relative_error(sum, want.grad) <= 1e-4);
        // The glyph without samples: no loss, untouched blocks.
        for (std::uint32_t q = 0; q < NOC_CHUNKS; ++q) {
            CHECK(got.losses[2 * NOC_CHUNKS + q] == 0.0f);
            for (std::uint32_t j = 0; j < P; ++j)
                REQUIRE(got.grads[(std::size_t(2 * NOC_CHUNKS) + q) * P + j] == 0.0f);
        }
    }

    // adam_flat_step sums the chunks of every model and clears them.
    std::vector<float> zero(std::size_t(2) * NOC_CHUNKS * P, 0.0f);
    std::vector<float> g1(P, 0.0f);
    SplitMix64 r(17);
    std::vector<float> blocks(zero.size());
    for (float& v : blocks)
        v = float(r.uniform() - 0.5);
    for (std::uint32_t q = 0; q < NOC_CHUNKS; ++q)
        for (std::uint32_t j = 0; j < P; ++j)
            g1[j] += blocks[(std::size_t(NOC_CHUNKS) + q) * P + j];
    cl::Buffer bp = upload(rt, f.params, "test"),
               bg = upload(rt, blocks, "test", Access::ReadWrite);
    std::vector<float> mz(2 * P, 0.0f);
    cl::Buffer bm = upload(rt, mz, "test", Access::ReadWrite),
               bv = upload(rt, mz, "test", Access::ReadWrite);
    AdamSettings adam;
    const double lr = 1e-2;
    Kernel(rt, prog, "adam_flat_step")
        .launch(cl::NDRange(2 * P), cl::NullRange, bp, bm, bv, bg, cl_uint(P), cl_uint(2),
                cl_uint(NOC_CHUNKS), adam_step_scalars(adam, 1, lr));
    std::vector<float> stepped = download<float>(rt, bp, 2 * P, "test");
    std::vector<float> pp = f.model, mm(P, 0.0f), vv(P, 0.0f);
    std::vector<double> gd(g1.begin(), g1.end());
    ref_adam_step(pp, mm, vv, gd, lr, 1, adam);
    double worst = 0;
    for (std::uint32_t j = 0; j < P; ++j)
        worst = test::worst_of(worst, std::fabs(double(stepped[P + j]) - pp[j]) / lr);
    CHECK(worst <= 1e-4);
    for (float x : download<float>(rt, bg, zero.size(), "test"))
        REQUIRE(x == 0.0f);
}

// Every gradient entry gets the same operations in the same order in both shapes
// (nerf_train.cl), so work-group size, round size and split change no bit.
// Not in the portable subset: on rusticl each model and round size is another variant for
// llvmpipe to compile, about 4 minutes on a fresh machine for these (it passes there: the
// training-step test above runs both shapes on every device).
TEST_CASE("NeRF-MLP training: both launch shapes give bit-identical gradients whatever their sizes",
          "[baseline][nerf][kernel][train]") {
    Runtime& rt = test::runtime();
    // The default model and one with its skip at the last layer and 8 octaves (the trainer test
    // below runs one without a skip in both shapes); two round sizes, since each is another
    // program variant for some drivers to compile (rusticl: minutes on a fresh machine).
    for (NerfConfig c : {NerfConfig{}, late_skip_config()}) {
        NerfStepCase k;
        NerfFixture f(c);
        cl::Program prog = nerf_training_program(rt, c);
        TrainLaunchChoice tile;
        tile.shape = TrainShape::Tile;
        const NerfStepResult want = run_nerf_step(rt, f, prog, k, tile);
        double scale = 0;
        for (float v : want.grads)
            scale = std::max(scale, double(std::fabs(v)));
        REQUIRE(scale > 0); // the comparison sees gradients
        for (const TrainLaunchChoice& ch : test::launch_choices({1, 7, 64}, {12, 32})) {
            // A work-item alone runs a round's every loop: more than a device with a loop limit
            // completes in one launch.
            if (ch.local == 1 && loop_iteration_limit(rt) > 0) continue;
            NerfStepResult got = run_nerf_step(rt, f, prog, k, ch);
            INFO(c.describe() << ": " << train_shape_name(got.plan.shape) << " shape, "
                              << got.plan.local << " work-items, rounds of " << got.plan.round
                              << ", " << got.plan.launches << " launches");
            REQUIRE(got.plan.shape == *ch.shape);
            if (ch.local && ch.local <= 16) CHECK(got.plan.local == ch.local);
            if (ch.positions && ch.positions >= got.plan.round) CHECK(got.plan.launches > 1);
            CHECK(got.losses == want.losses);
            std::size_t differ = 0;
            for (std::size_t i = 0; i < want.grads.size(); ++i)
                differ += got.grads[i] != want.grads[i];
            CHECK(differ == 0);
        }
    }
}

TEST_CASE("NeRF-MLP render kernel matches the twin", "[baseline][nerf][kernel]") {
    Runtime& rt = test::runtime();
    NerfConfig c = plain_config();
    NerfModels m;
    m.config = c;
    m.glyphs = 2;
    m.size = 16;
    NerfFixture f(c);
    m.params = f.params;
    // Every state in the masks: band where the network is drawn, interior and exterior.
    SplitMix64 r(12);
    for (int i = 0; i < 2 * 16 * 16; ++i)
        m.masks.push_back(static_cast<std::uint8_t>(r.next() % 4 == 0   ? NOC_MASK_INTERIOR
                                                    : r.next() % 3 == 0 ? NOC_MASK_EXTERIOR
                                                                        : NOC_MASK_BAND));
    RenderSettings s;
    // Not a multiple of the tile in width; a soft edge so the opacity is not all 0 and 1.
    s.pixels_per_texel = 0.3f;
    std::vector<std::vector<float>> got = render_nerf(rt, m, 37, 23, s);
    REQUIRE(got.size() == 2);
    std::vector<float> model0(f.params.begin(), f.params.begin() + c.total_params());
    std::vector<std::uint8_t> mask0(m.masks.begin(), m.masks.begin() + 256),
        mask1(m.masks.begin() + 256, m.masks.end());
    std::vector<float> want0 = nerf_render_reference(c, model0, mask0, 16, 37, 23, s);
    std::vector<float> want1 = nerf_render_reference(c, f.model, mask1, 16, 37, 23, s);
    CHECK(test::max_abs_diff(got[0], want0) <= 1e-4);
    CHECK(test::max_abs_diff(got[1], want1) <= 1e-4);
    double lo = 1, hi = 0;
    for (float v : want1)
        lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
    CHECK(hi - lo > 0.1); // the comparison saw an image, not a constant
}

TEST_CASE("NeRF-MLP training learns a glyph, whatever glyphs share its batch",
          "[baseline][nerf][train][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'A', U'o'});
    TrainSettings ts;
    ts.iterations = 300;
    ts.batch = 2048;
    ts.decay_every = 150;
    ts.report_every = 10;
    std::vector<double> losses;
    NerfTrainer trainer(rt, NerfConfig{}, ts);
    NerfModels both = trainer.train(test::shapes_of(glyphs), {U'A', U'o'}, 64, kDefaultSpread,
                                    [&](const TrainProgress& p) { losses.push_back(p.loss); });
    REQUIRE(losses.size() == 30);
    CHECK(losses.back() < 0.25 * losses.front());
    std::vector<PreparedGlyph> alone_g = {glyphs[1]};
    NerfModels alone = trainer.train(test::shapes_of(alone_g), {U'o'});
    const std::uint32_t P = NerfConfig{}.total_params();
    CHECK(std::equal(alone.params.begin(), alone.params.end(), both.params.begin() + P));
    // It draws the glyph better than its initialisation does (against the exact coverage at 128
    // pixels; the mask alone gets the interior and exterior right).
    std::vector<float> cover = coverage_reference(glyphs[0].shape, 64, 128, 128);
    NerfModels initial = both;
    std::vector<float> init = nerf_init(NerfConfig{}, glyph_seed(ts.seed, U'A'));
    std::copy(init.begin(), init.end(), initial.params.begin());
    double trained = score_images(render_nerf(rt, both, 128, 128)[0], cover, 128, 128).psnr;
    double untrained = score_images(render_nerf(rt, initial, 128, 128)[0], cover, 128, 128).psnr;
    INFO("PSNR " << untrained << " -> " << trained);
    CHECK(trained > untrained + 3.0);
}

// A short run end to end (samples, steps, Adam): the launch shape changes no parameter.
TEST_CASE("NeRF-MLP trainer: both launch shapes train the same models", "[baseline][nerf][train]") {
    Runtime& rt = test::runtime();
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'o', U' '});
    TrainSettings ts;
    ts.iterations = 6;
    ts.batch = 256;
    ts.report_every = 3;
    NerfConfig c = plain_config();
    NerfTrainer trainer(rt, c, ts);
    trainer.set_shape(TrainShape::Tile);
    NerfModels tile = trainer.train(test::shapes_of(glyphs), {U'o', U' '}, 32);
    REQUIRE(trainer.last_shape() == TrainShape::Tile);
    trainer.set_shape(TrainShape::WorkGroup);
    NerfModels group = trainer.train(test::shapes_of(glyphs), {U'o', U' '}, 32);
    REQUIRE(trainer.last_shape() == TrainShape::WorkGroup);
    REQUIRE(tile.params.size() == 2 * std::size_t(c.total_params()));
    std::size_t differ = 0;
    for (std::size_t i = 0; i < tile.params.size(); ++i)
        differ += tile.params[i] != group.params[i];
    CHECK(differ == 0);
    CHECK(tile.last_loss == group.last_loss);
    // Training moved the glyph's model away from its initialisation.
    const auto init = nerf_init(c, glyph_seed(ts.seed, U'o'));
    CHECK(test::max_abs_diff(
              std::vector<float>(tile.params.begin(), tile.params.begin() + c.total_params()),
              std::vector<float>(init.begin(), init.end())) > 1e-4);
}

TEST_CASE("NeRF-MLP trainer refuses an image phase", "[baseline][nerf]") {
    TrainSettings ts;
    ts.image.iterations = 10;
    CHECK(test::error_kind_of([&] { NerfTrainer(test::runtime(), NerfConfig{}, ts); }) ==
          ErrorKind::InvalidArgument);
}

TEST_CASE("NeRF-MLP scene kernel matches the twin", "[baseline][nerf][kernel][scene]") {
    Runtime& rt = test::runtime();
    NerfConfig c = plain_config();
    NerfFixture f(c);
    NerfModels m;
    m.config = c;
    m.glyphs = 2;
    m.size = 16;
    m.params = f.params;
    SplitMix64 r(13);
    for (int i = 0; i < 2 * 16 * 16; ++i)
        m.masks.push_back(static_cast<std::uint8_t>(r.next() % 4 == 0   ? NOC_MASK_INTERIOR
                                                    : r.next() % 3 == 0 ? NOC_MASK_EXTERIOR
                                                                        : NOC_MASK_BAND));
    SceneSettings ss;
    ss.instances = 24;
    ss.width = 150; // not a multiple of the shading tile
    ss.height = 90;
    ss.min_size = 10;
    ss.max_size = 60;
    Scene scene = generate_scene(ss, 2);
    scene.instances[3].color[3] = 0.5f; // a translucent one
    NerfSceneRenderer renderer(rt, m);
    renderer.set_scene(scene);
    RasterTimings t = renderer.render();
    CHECK(t.total_s > 0);
    std::vector<std::uint32_t> got = renderer.read_frame();
    std::vector<std::uint32_t> want = render_scene_opacity_reference(
        scene, 16, [&](std::uint32_t g, double u, double v, double kpx) {
            return nerf_scene_opacity_reference(m, g, u, v, kpx);
        });
    CHECK(test::max_channel_diff(got, want) <= 1);
    std::size_t lit = 0;
    for (std::uint32_t p : want)
        lit += (p & 0xFFFFFFu) != 0;
    CHECK(lit > want.size() / 10); // the instances drew something

    Scene bad = scene;
    bad.instances[5].texture = 2;
    CHECK_THROWS_WITH(renderer.set_scene(bad), Catch::Contains("instance 5"));
}

// The trainer steps with the schedule's rate of each step: decayed by 1e-30 after the first
// step, three steps train the models one step does (and at the full rate they move on).
TEST_CASE("NeRF-MLP trainer: each step at the learning-rate schedule's rate",
          "[baseline][nerf][train][portable]") {
    Runtime& rt = test::runtime();
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs("Arimo-Regular.ttf", {U'o'});
    const NerfConfig c = plain_config();
    TrainSettings ts;
    ts.batch = 256;
    ts.report_every = 1;
    ts.decay_every = 1;
    ts.lr_decay = 1e-30;
    auto train = [&](int iterations) {
        ts.iterations = iterations;
        return NerfTrainer(rt, c, ts).train(test::shapes_of(glyphs), {U'o'}, 32).params;
    };
    const std::vector<float> one = train(1), three = train(3);
    ts.lr_decay = 1;
    const std::vector<float> full = train(3);
    const double late = test::max_abs_diff(one, three), moved = test::max_abs_diff(one, full);
    INFO("steps 2 and 3 at lr * 1e-30 moved " << late << ", at lr " << moved);
    CHECK(late < 1e-6);
    CHECK(moved > 1e-4);
}

// The one Adam set-up and the one learning-rate schedule: their values against hand-computed
// ones, the step count's convention, and the flat blocks' sum against the twin.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/adam_state.hpp"
#include "noc/model/lr_schedule.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/runtime/device_memory.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace noc;

TEST_CASE("Adam's step scalars are the rounded bias corrections of a 1-based step",
          "[model][adam]") {
    AdamSettings a; // beta1 0.9, beta2 0.99
    const NocAdamStep s1 = adam_step_scalars(a, 1, 0.01);
    CHECK(s1.lr == 0.01f);
    CHECK(s1.beta1 == 0.9f);
    CHECK(s1.beta2 == 0.99f);
    CHECK(s1.eps == static_cast<float>(a.eps));
    CHECK(s1.bias1 == static_cast<float>(1 - 0.9));  // 0.1
    CHECK(s1.bias2 == static_cast<float>(1 - 0.99)); // 0.01
    const NocAdamStep s3 = adam_step_scalars(a, 3, 0.5);
    CHECK(s3.bias1 == static_cast<float>(1 - 0.729));    // 1 - 0.9^3
    CHECK(s3.bias2 == static_cast<float>(1 - 0.970299)); // 1 - 0.99^3
    CHECK(s3.lr == 0.5f);
}

TEST_CASE("the learning-rate schedule decays stepwise or smoothly to its final factor",
          "[model][adam]") {
    const LrSchedule stepped = LrSchedule::stepped(1.0, 0.5, 3);
    CHECK(stepped.at(0) == 1.0);
    CHECK(stepped.at(2) == 1.0);
    CHECK(stepped.at(3) == 0.5);
    CHECK(stepped.at(8) == 0.25);
    const LrSchedule smooth = LrSchedule::smooth(0.2, 0.01, 5); // 0.2 * 0.01^(t / 4)
    CHECK(smooth.at(0) == 0.2);
    CHECK(smooth.at(2) == Approx(0.02).epsilon(1e-12)); // halfway: sqrt(0.01) = 0.1
    CHECK(smooth.at(4) == Approx(0.002).epsilon(1e-12));
    CHECK(LrSchedule::smooth(0.3, 0.1, 1).at(0) == 0.3); // one step: no decay to spread
}

TEST_CASE("FlatAdam sums gradient blocks in order, steps like the twin and counts from 1",
          "[model][adam][kernel]") {
    Runtime& rt = test::runtime();
    const std::size_t per = 5, models = 2, chunks = 3;
    std::vector<float> p = {0.1f, -0.2f, 0.3f, 0.0f, 1.0f, 2.0f, -1.0f, 0.5f, 0.25f, -0.75f};
    cl::Buffer bp = upload(rt, p, "params", Access::ReadWrite);
    cl::Program prog = build_program(rt, {"model/adam.cl"});
    AdamSettings a;
    FlatAdam adam(rt, prog, bp, per, models, chunks, a, "test Adam");
    std::vector<float> ref = p, m(p.size(), 0.0f), v(p.size(), 0.0f);
    for (int t = 1; t <= 2; ++t) {
        std::vector<float> blocks(per * models * chunks);
        for (std::size_t i = 0; i < blocks.size(); ++i)
            blocks[i] = 0.1f * float(int(i % 7) - 3) + 0.05f * float(t);
        write_bytes(rt, adam.gradients(), 0, blocks.size() * sizeof(float), blocks.data(),
                    "gradients");
        std::vector<double> g(p.size(), 0.0);
        for (std::size_t model = 0; model < models; ++model)
            for (std::size_t k = 0; k < chunks; ++k)
                for (std::size_t j = 0; j < per; ++j)
                    g[model * per + j] += blocks[(model * chunks + k) * per + j];
        adam.apply(0.05);
        CHECK(adam.steps() == t);
        ref_adam_step(ref, m, v, g, 0.05, t, a);
    }
    const std::vector<float> got = download<float>(rt, bp, p.size(), "params");
    // The twin computes in double. The kernel's step term lr (m / b1) / (sqrt(v / b2) + eps) has
    // two divisions (2.5 ulp each, OpenCL C's bound), a sqrt (3 ulp) and correctly rounded
    // +, -, *: under 12 ulp = 12 * 2^-23 relative, at most 1.5e-6 * lr = 7e-8 here; storing p
    // (|p| <= 2.1) rounds by 2^-23 * 2.1 / 2 = 1.3e-7. Two steps: under 5e-7, so 1e-6 holds on
    // any conforming device.
    CHECK(test::max_abs_diff(got, ref) <= 1e-6);
    // The blocks are zeroed for the next step.
    for (float x : download<float>(rt, adam.gradients(), per * models * chunks, "gradients"))
        CHECK(x == 0.0f);
}

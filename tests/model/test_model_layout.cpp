#include "noc/model/cache_buffer_layout.hpp"
#include "noc/model/model_init.hpp"
#include "noc/model/model_reference.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

using namespace noc;

TEST_CASE("the default model is the paper's", "[model]") {
    ModelConfig c;
    CHECK(c.resolution(0) == 16);
    CHECK(c.resolution(1) == 24);
    CHECK(c.resolution(2) == 36);
    CHECK(c.resolution(3) == 54);
    for (int l = 0; l < 4; ++l)
        CHECK(c.dense(l)); // 55^2 = 3025 <= 2^14
    CHECK(c.inputs() == 8);
    CHECK(c.total_params() ==
          (17 * 17 + 25 * 25 + 37 * 37 + 55 * 55) * 2 + (8 * 64 + 64) + (64 * 64 + 64) + (64 + 1));
    ModelConfig small = c;
    small.log2_table_size = 9; // 512 entries: levels 1.. are hashed
    CHECK(small.dense(0));
    CHECK_FALSE(small.dense(1));
    CHECK(small.entries(1) == 512);
    CHECK(small.to_defines().find("-DNOC_DENSE_LIST=1,0,0,0") != std::string::npos);
    ModelConfig bad = c;
    bad.hidden = 40;
    CHECK_THROWS_AS(bad.validate(), Error);
}

TEST_CASE("cache buffer layout: components of all models, 256-byte strides", "[model][cbl]") {
    ModelConfig c;
    CacheBufferLayout l(c, 5);
    const auto& comps = l.components();
    REQUIRE(comps.size() == 4 + 3);
    std::uint64_t expect = 0;
    for (const CblComponent& k : comps) {
        CHECK(k.offset == expect);
        CHECK(k.stride % 64 == 0);
        CHECK(k.stride >= k.size);
        CHECK(k.stride < k.size + 64);
        expect += std::uint64_t(k.stride) * 5;
    }
    CHECK(l.total_floats() == expect);
    CHECK(l.grid_offset(2, 1) == comps[1].offset + 2 * comps[1].stride);
    CHECK(l.bias_offset(3, 0) == l.weight_offset(3, 0) + 8 * 64);

    std::vector<float> buf(l.total_floats(), -1.0f);
    std::vector<std::vector<float>> models;
    for (std::uint32_t m = 0; m < 5; ++m) {
        models.push_back(init_model(c, 100 + m));
        l.scatter_model(m, models.back(), buf);
    }
    for (std::uint32_t m = 0; m < 5; ++m)
        CHECK(l.gather_model(m, buf) == models[m]);
    std::vector<std::uint32_t> dir = l.directory();
    REQUIRE(dir.size() == 3 * comps.size());
    CHECK(dir[3 * 4 + 1] == comps[4].stride);
    CHECK(dir[3 * 4 + 2] == 8 * 64 + 64);

    // The transposed copy: layer weights [in][out] at [out][in], all else unchanged.
    std::vector<float> t = l.transposed_weights(buf);
    REQUIRE(t.size() == buf.size());
    std::uint64_t w = l.weight_offset(3, 1), b = l.bias_offset(3, 1);
    CHECK(t[w + 5 * 64 + 7] == buf[w + 7 * 64 + 5]);
    CHECK(t[w + 0 * 64 + 63] == buf[w + 63 * 64 + 0]);
    CHECK(t[b + 9] == buf[b + 9]);
    std::uint64_t w0 = l.weight_offset(1, 0);
    CHECK(t[w0 + 10 * 8 + 3] == buf[w0 + 3 * 64 + 10]); // 8 inputs, 64 outputs
    CHECK(t[l.grid_offset(4, 2) + 17] == buf[l.grid_offset(4, 2) + 17]);
}

TEST_CASE("model initialisation is seeded and portable", "[model]") {
    ModelConfig c;
    // Portable: the first grid parameter of seed 0 is splitmix64's published first output
    // for seed 0, 0xE220A8397B1DCDAF, as a uniform in [-1e-4, 1e-4) (53 high bits).
    const double u0 = double(0xE220A8397B1DCDAFull >> 11) * 0x1.0p-53;
    CHECK(init_model(c, 0)[packed_grid_offset(c, 0)] == static_cast<float>((2 * u0 - 1) * 1e-4));
    CHECK(init_model(c, 7) != init_model(c, 8));
    CHECK(glyph_seed(1, 'A') != glyph_seed(1, 'B'));
    std::vector<float> p = init_model(c, 3);
    CHECK(p[packed_layer_offset(c, 2) + 64] == 0.5f); // output bias
    SplitMix64 r(0);
    CHECK(r.next() == 0xE220A8397B1DCDAFull); // splitmix64's published first output for seed 0
}

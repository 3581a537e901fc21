// SplitMix64 against the published reference outputs, and its uniform() doubles.
#include "noc/runtime/random.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

using namespace noc;

TEST_CASE("SplitMix64 reproduces the reference outputs", "[runtime][random]") {
    // Vigna's splitmix64.c seeded with 0.
    SplitMix64 zero(0);
    CHECK(zero.next() == 0xE220A8397B1DCDAFull);
    CHECK(zero.next() == 0x6E789E6AA1B965F4ull);
    CHECK(zero.next() == 0x06C45D188009454Full);
    // The state advances by the golden-ratio increment, once per output.
    CHECK(zero.state == 3 * 0x9E3779B97F4A7C15ull);

    // The widely quoted sequence for seed 1234567.
    SplitMix64 r(1234567);
    const std::vector<std::uint64_t> expected = {6457827717110365317ull, 3203168211198807973ull,
                                                 9817491932198370423ull, 4593380528125082431ull,
                                                 16408922859458223821ull};
    for (std::uint64_t e : expected)
        CHECK(r.next() == e);
}

TEST_CASE("SplitMix64 uniform() is the top 53 bits, from 0 up to 1", "[runtime][random]") {
    SplitMix64 a(42), b(42);
    for (int i = 0; i < 10; ++i) {
        std::uint64_t bits = b.next() >> 11;
        CHECK(a.uniform() == static_cast<double>(bits) / 9007199254740992.0);
    }

    SplitMix64 r(7);
    const int n = 100000;
    double sum = 0, lo = 1, hi = 0;
    int below_quarter = 0;
    for (int i = 0; i < n; ++i) {
        double u = r.uniform();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        sum += u;
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        below_quarter += u < 0.25;
    }
    // Standard error of the mean is 0.29 / sqrt(n) ~ 0.0009.
    CHECK(sum / n == Approx(0.5).margin(0.005));
    CHECK(double(below_quarter) / n == Approx(0.25).margin(0.01));
    CHECK(lo < 1e-3);
    CHECK(hi > 1 - 1e-3);
}

TEST_CASE("SplitMix64 streams depend on the seed", "[runtime][random]") {
    SplitMix64 a(1), b(1), c(2);
    std::vector<std::uint64_t> xa, xb, xc;
    for (int i = 0; i < 8; ++i) {
        xa.push_back(a.next());
        xb.push_back(b.next());
        xc.push_back(c.next());
    }
    CHECK(xa == xb);
    for (int i = 0; i < 8; ++i)
        CHECK(xa[std::size_t(i)] != xc[std::size_t(i)]);
}

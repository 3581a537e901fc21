// ErrorStats, the RMS and maximum that bake and eval print as a model's error, against values
// computed by hand.
#include "noc/eval/model_accuracy.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace noc;

TEST_CASE("error statistics: RMS and maximum of absolute errors, merged by counts",
          "[eval][accuracy]") {
    ErrorStats a;
    a.add(3);
    a.add(-4); // |e|: the sign does not matter
    a.finish();
    CHECK(a.count == 2);
    CHECK(a.max == 4);
    CHECK(a.rms == Approx(std::sqrt((9.0 + 16.0) / 2))); // 3.5355

    // Merging sums squares and counts, not RMS values: {3, -4} and {12} give sqrt(169 / 3).
    ErrorStats b;
    b.add(12);
    ErrorStats all;
    all.merge(a);
    all.merge(b);
    all.finish();
    CHECK(all.count == 3);
    CHECK(all.max == 12);
    CHECK(all.rms == Approx(std::sqrt(169.0 / 3)));

    ErrorStats none;
    none.finish();
    CHECK(none.rms == 0);
    CHECK(none.max == 0);
}

TEST_CASE("error statistics: a NaN error makes the maximum NaN, also through a merge",
          "[eval][accuracy]") {
    ErrorStats a;
    a.add(1);
    a.add(std::numeric_limits<double>::quiet_NaN());
    a.add(2); // std::max would drop the NaN here
    CHECK(std::isnan(a.max));
    ErrorStats b;
    b.add(5);
    b.merge(a);
    CHECK(std::isnan(b.max));
    b.finish();
    CHECK(std::isnan(b.rms));
}

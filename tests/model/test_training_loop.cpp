// The training loop's report schedule (model/training_loop.hpp): which steps report, from the
// pace the reports measure. Pure bookkeeping: the seconds are made up, no clock is read.
#include "noc/model/training_loop.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace noc;

namespace {

// The steps a loop of `iterations` reports after when each step takes `pace` seconds.
std::vector<int> reports(int iterations, int every, double interval, double pace) {
    ReportSchedule s(iterations, every, interval);
    std::vector<int> at;
    for (int done = 1; done <= iterations; ++done)
        if (s.due(done)) {
            at.push_back(done);
            s.reported(done, done * pace);
        }
    return at;
}

} // namespace

TEST_CASE("without an interval, a report every report_every steps and at the last",
          "[train][report][portable]") {
    CHECK(reports(250, 100, 0, 1.0) == std::vector<int>{100, 200, 250});
    CHECK(reports(20, 100, 0, 1.0) == std::vector<int>{20});
    CHECK(reports(3, 1, 0, 1.0) == std::vector<int>{1, 2, 3});
}

TEST_CASE("with an interval, the first step reports and then reports come about that far apart",
          "[train][report][portable]") {
    // 0.5 s a step, 5 s apart: the first step (the warm-up), then every 10 steps.
    const std::vector<int> slow = reports(1000, 100, 5.0, 0.5);
    REQUIRE(slow.size() > 2);
    CHECK(slow.front() == 1);
    CHECK(slow.back() == 1000);
    for (std::size_t i = 1; i < slow.size(); ++i) {
        CHECK(slow[i] - slow[i - 1] >= 1);
        CHECK((slow[i] - slow[i - 1]) * 0.5 <= 5.0); // never more than the interval apart
    }
    CHECK(slow[1] == 11);
    // Fast steps: never further apart than report_every, on its multiples as without one.
    CHECK(reports(300, 100, 5.0, 0.001) == std::vector<int>{1, 100, 200, 300});
    // Steps slower than the interval, or an interval the test sets tiny: every step.
    CHECK(reports(5, 100, 5.0, 10.0) == std::vector<int>{1, 2, 3, 4, 5});
    CHECK(reports(5, 100, 1e-9, 0.001) == std::vector<int>{1, 2, 3, 4, 5});
}

TEST_CASE("the report schedule follows the pace as it changes", "[train][report][portable]") {
    ReportSchedule s(10000, 100, 5.0);
    CHECK(s.next() == 1);
    s.reported(1, 2.0); // a slow first step (the warm-up): the next report after two more
    CHECK(s.next() == 3);
    s.reported(3, 2.25); // 0.125 s a step since: 40 steps
    CHECK(s.next() == 43);
    s.reported(43, 7.25);
    CHECK(s.next() == 83);
    s.reported(83, 12.25); // 40 more, but not past the multiple of 100
    CHECK(s.next() == 100);
    CHECK_FALSE(s.due(99));
    CHECK(s.due(100));
}

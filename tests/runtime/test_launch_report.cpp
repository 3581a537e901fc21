// The --profile table: rows by total time, shares and means computed by hand.
#include "noc/runtime/launch_report.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <vector>

using namespace noc;

TEST_CASE("the kernel time table sorts by total time and sums to the whole", "[runtime][profile]") {
    CHECK(launch_time_table({}).empty());
    std::map<std::string, LaunchTime> t;
    t["bfi_infer"] = {1, 0.001};  // 1 ms, 25 %
    t["train_step"] = {4, 0.003}; // 3 ms, 75 %, 750 us a launch
    t["adam_step"] = {2, 0.0};    // recorded, no time: last
    std::istringstream table(launch_time_table(t));
    std::vector<std::string> lines;
    for (std::string l; std::getline(table, l);)
        lines.push_back(l);
    REQUIRE(lines.size() == 5);
    CHECK(lines[0].rfind("kernel", 0) == 0);
    auto fields = [](const std::string& l) {
        std::istringstream in(l);
        std::vector<std::string> f;
        for (std::string w; in >> w;)
            f.push_back(w);
        return f;
    };
    using V = std::vector<std::string>;
    CHECK(fields(lines[1]) == V{"train_step", "4", "3.000", "75.0%", "750.0"});
    CHECK(fields(lines[2]) == V{"bfi_infer", "1", "1.000", "25.0%", "1000.0"});
    CHECK(fields(lines[3]) == V{"adam_step", "2", "0.000", "0.0%", "0.0"});
    CHECK(fields(lines[4]) == V{"(all)", "7", "4.000", "100.0%", "571.4"});
}

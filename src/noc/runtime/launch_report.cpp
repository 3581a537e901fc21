#include "noc/runtime/launch_report.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace noc {

std::string launch_time_table(const std::map<std::string, LaunchTime>& times) {
    if (times.empty()) return {};
    std::vector<std::pair<std::string, LaunchTime>> rows(times.begin(), times.end());
    // Longest first; a name breaks ties, so the table does not depend on the map's order.
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        return a.second.seconds != b.second.seconds ? a.second.seconds > b.second.seconds
                                                    : a.first < b.first;
    });
    double total = 0;
    std::size_t launches = 0, width = 6;
    for (const auto& r : rows) {
        total += r.second.seconds;
        launches += r.second.launches;
        width = std::max(width, r.first.size());
    }
    std::string out;
    char line[512];
    auto row = [&](const std::string& name, std::size_t n, double s) {
        const double share = total > 0 ? 100.0 * s / total : 0.0;
        std::snprintf(line, sizeof line, "%-*s %10zu %12.3f %6.1f%% %12.1f\n", int(width),
                      name.c_str(), n, 1e3 * s, share, n ? 1e6 * s / double(n) : 0.0);
        out += line;
    };
    std::snprintf(line, sizeof line, "%-*s %10s %12s %7s %12s\n", int(width), "kernel", "launches",
                  "total ms", "share", "mean us");
    out += line;
    for (const auto& r : rows)
        row(r.first, r.second.launches, r.second.seconds);
    row("(all)", launches, total);
    return out;
}

} // namespace noc

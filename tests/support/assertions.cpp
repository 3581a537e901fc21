#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace noc::test {

ErrorKind error_kind_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.kind();
    }
    FAIL("expected a noc::Error");
    return ErrorKind::Io;
}

double worst_of(double worst, double e) {
    if (std::isnan(worst) || std::isnan(e)) return std::numeric_limits<double>::quiet_NaN();
    return std::max(worst, e);
}

double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return std::numeric_limits<double>::quiet_NaN();
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = worst_of(worst, std::fabs(double(a[i]) - double(b[i])));
    return worst;
}

double max_relative_error(const std::vector<float>& got, const std::vector<double>& want) {
    double scale = 0, worst = 0;
    for (double x : want)
        scale = worst_of(scale, std::fabs(x));
    if (got.size() != want.size() || !(scale > 0)) return std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < want.size(); ++i)
        worst = worst_of(worst, std::fabs(double(got[i]) - want[i]));
    return worst / scale;
}

void check_closed(const Shape& s) {
    for (const Contour& c : s.contours) {
        REQUIRE_FALSE(c.segments.empty());
        for (std::size_t i = 0; i < c.segments.size(); ++i) {
            Vec2 end = c.segments[i].end();
            Vec2 next = c.segments[(i + 1) % c.segments.size()].start();
            CHECK(end.x == next.x);
            CHECK(end.y == next.y);
        }
    }
}

int max_channel_diff(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    REQUIRE(a.size() == b.size());
    int worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 4; ++c)
            worst = std::max(worst,
                             std::abs(int((a[i] >> (8 * c)) & 255) - int((b[i] >> (8 * c)) & 255)));
    return worst;
}

// Here, not in test_helpers.cpp: the warning is Catch2's, and the support library also serves
// programs without Catch2 (make_test_pack, ...).
bool lacks(Need need, const std::string& what) {
    std::string reason = missing(need);
    if (reason.empty()) return false;
    WARN("skipped on " << runtime().info().platform << " " << runtime().info().name << ": " << what
                       << " needs what it lacks: " << reason);
    return true;
}

} // namespace noc::test

#include "support/assertions.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>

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

int max_channel_diff(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    REQUIRE(a.size() == b.size());
    int worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 4; ++c)
            worst = std::max(worst,
                             std::abs(int((a[i] >> (8 * c)) & 255) - int((b[i] >> (8 * c)) & 255)));
    return worst;
}

} // namespace noc::test

#pragma once
// Checks shared by the unit tests (they use Catch2, so they live outside the support library
// that the benchmarks link too).
#include "noc/runtime/errors.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace noc::test {

// The kind of the noc::Error that f throws; fails the test when it throws none.
ErrorKind error_kind_of(const std::function<void()>& f);

// The larger of the worst error so far and e, where a NaN stays NaN (std::max drops it), so a
// NaN anywhere fails every `worst <= tolerance` check.
double worst_of(double worst, double e);
// The largest |a[i] - b[i]|, NaN when either holds a NaN or they differ in size.
double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b);

// The largest difference of one 8-bit channel between two RGBA8 frames of the same size.
int max_channel_diff(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b);

} // namespace noc::test

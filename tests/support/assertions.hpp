#pragma once
// Checks shared by the unit tests (they use Catch2, so they live outside the support library
// that the benchmarks link too).
#include "noc/geometry/shape.hpp"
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

// The largest |got[i] - want[i]| over the largest |want[i]| (a kernel against its
// double-precision twin); NaN on a NaN, a size mismatch or an all-zero want.
double max_relative_error(const std::vector<float>& got, const std::vector<double>& want);

// Every contour of s is non-empty and closed: each segment ends where the next starts.
void check_closed(const Shape& s);

// The largest difference of one 8-bit channel between two RGBA8 frames of the same size.
int max_channel_diff(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b);

} // namespace noc::test

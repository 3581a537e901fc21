#pragma once
// The portable random generator every seeded part of noc uses (model initialisation, training
// samples, benchmark scenes): splitmix64, identical on every compiler and standard library.
#include "noc/export/noc_base_export.h"

#include <cstdint>

namespace noc {

struct NOC_BASE_EXPORT SplitMix64 {
    std::uint64_t state;
    explicit SplitMix64(std::uint64_t s) : state(s) {}
    std::uint64_t next();
    // Uniform in [0, 1), 53 random bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

} // namespace noc

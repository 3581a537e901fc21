// libFuzzer target: any bytes given to the .nocpack parser either load or raise noc::Error,
// never crash or allocate without bound. Half of the inputs get their total size and CRC-32s
// repaired first, so mutations reach the checks behind the checksums.
// Build: cmake -DCMAKE_CXX_COMPILER=clang++-14 -DNOC_BUILD_FUZZERS=ON; run with a corpus of packs.
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/errors.hpp"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

void put32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
        p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put64(std::uint8_t* p, std::uint64_t v) {
    for (int i = 0; i < 8; ++i)
        p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint64_t get64(const std::uint8_t* p) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i)
        v = (v << 8) | p[i];
    return v;
}
std::uint32_t crc(const std::uint8_t* p, std::size_t n) {
    return static_cast<std::uint32_t>(crc32(0L, p, static_cast<uInt>(n)));
}

// Layout of nocpack.cpp: header 64 bytes (total size at 16, section count at 24, CRC at 28),
// then 32-byte section entries (offset at 8, length at 16, CRC at 24): 4 of them in versions
// 1 and 2, 5 (FONT added) from version 3.
void repair(std::vector<std::uint8_t>& f) {
    if (f.size() < 64 + 5 * 32) return;
    put64(f.data() + 16, f.size());
    const int sections = f[8] >= 3 ? 5 : 4;
    for (int s = 0; s < sections; ++s) {
        std::uint8_t* e = f.data() + 64 + 32 * s;
        std::uint64_t off = get64(e + 8), len = get64(e + 16);
        if (off <= f.size() && len <= f.size() - off) put32(e + 24, crc(f.data() + off, len));
    }
    put32(f.data() + 28, 0);
    put32(f.data() + 28, crc(f.data(), 64));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> f(data, data + size);
    if (size > 0 && (data[size - 1] & 1)) repair(f);
    try {
        noc::NocPack p = noc::parse_nocpack(f.data(), f.size(), "fuzz.nocpack");
        (void)p;
    } catch (const noc::Error&) {
    }
    return 0;
}

// libFuzzer target: any bytes given to the .nocpack parser either load or raise noc::Error,
// never crash or allocate without bound. Half of the inputs get their total size and CRC-32s
// repaired first, so mutations reach the checks behind the checksums. A pack that loads must
// survive the writer: parse -> write -> parse gives the same pack, and writing that again gives
// the same bytes (a scratch file in /dev/shm or /tmp, one per process).
// Build: cmake -DCMAKE_CXX_COMPILER=clang++-14 -DNOC_BUILD_FUZZERS=ON; run with a corpus of packs.
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/errors.hpp"

#include <zlib.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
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

template <class T> bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}
template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Every field a pack stores, compared bit for bit (the reader admits no NaN).
bool same_pack(const noc::NocPack& a, const noc::NocPack& b) {
    bool same = a.config == b.config && a.font_name == b.font_name &&
                a.font_family == b.font_family && same_bits(a.units_per_em, b.units_per_em) &&
                a.texture_size == b.texture_size && same_bits(a.margin, b.margin) &&
                same_bits(a.spread, b.spread) && a.notes == b.notes &&
                a.has_training == b.has_training && a.has_font_identity == b.has_font_identity &&
                a.font_file == b.font_file && a.masks == b.masks && a.storage == b.storage &&
                same_bits(a.params, b.params) && a.glyphs.size() == b.glyphs.size();
    for (std::size_t i = 0; same && i < a.glyphs.size(); ++i)
        same = same_bits(a.glyphs[i], b.glyphs[i]);
    if (same && a.has_training) {
        const noc::TrainSettings &x = a.training, &y = b.training;
        same = x.iterations == y.iterations && x.batch == y.batch && same_bits(x.lr, y.lr) &&
               same_bits(x.lr_decay, y.lr_decay) && x.decay_every == y.decay_every &&
               same_bits(x.adam.beta1, y.adam.beta1) && same_bits(x.adam.beta2, y.adam.beta2) &&
               same_bits(x.adam.eps, y.adam.eps) && same_bits(x.huber_beta, y.huber_beta) &&
               x.seed == y.seed && same_bits(x.frac_centres, y.frac_centres) &&
               same_bits(x.frac_near, y.frac_near) && x.samples.near == y.samples.near &&
               x.samples.band == y.samples.band &&
               same_bits(x.samples.near_offset, y.samples.near_offset);
    }
    if (same && a.has_font_identity) {
        const noc::PackFontIdentity &x = a.font, &y = b.font;
        same = x.style == y.style && x.postscript_name == y.postscript_name &&
               x.face_index == y.face_index && same_bits(x.ascender, y.ascender) &&
               same_bits(x.descender, y.descender) && same_bits(x.line_gap, y.line_gap) &&
               same_bits(x.line_height, y.line_height) &&
               same_bits(x.underline_position, y.underline_position) &&
               same_bits(x.underline_thickness, y.underline_thickness) &&
               x.file_size == y.file_size && x.sha256 == y.sha256;
    }
    return same;
}

const std::string& scratch() {
    static const std::string path =
        (std::filesystem::is_directory("/dev/shm") ? std::string("/dev/shm")
                                                   : std::string("/tmp")) +
        "/fuzz_nocpack-" + std::to_string(::getpid()) + ".nocpack";
    return path;
}

std::vector<std::uint8_t> written(const noc::NocPack& p) {
    noc::write_nocpack(scratch(), p);
    std::ifstream in(scratch(), std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in),
                                     std::istreambuf_iterator<char>());
}

[[noreturn]] void oracle_failed(const char* what) {
    std::fprintf(stderr, "fuzz_nocpack: round trip: %s\n", what);
    std::abort();
}

// parse -> write -> parse is the identity, and writing is deterministic.
void round_trip(noc::NocPack p) {
    std::vector<std::uint8_t> once;
    try {
        once = written(p);
    } catch (const noc::Error& e) {
        // The one pack the reader takes and the writer refuses: zlib storage of values that
        // deflate past the reader's bound (a weakly compressed stream of zeros, recompressed).
        if (!p.storage.compressed || std::strstr(e.what(), "store them uncompressed") == nullptr)
            oracle_failed(e.what());
        p.storage.compressed = false;
        once = written(p);
    }
    noc::NocPack back = noc::parse_nocpack(once.data(), once.size(), "written.nocpack");
    if (!same_pack(p, back)) oracle_failed("the pack read back differs");
    if (written(back) != once) oracle_failed("writing the pack read back gives other bytes");
    std::remove(scratch().c_str());
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> f(data, data + size);
    if (size > 0 && (data[size - 1] & 1)) repair(f);
    noc::NocPack p;
    try {
        p = noc::parse_nocpack(f.data(), f.size(), "fuzz.nocpack");
    } catch (const noc::Error&) {
        return 0;
    }
    round_trip(std::move(p)); // an Error from here on is a finding: not caught
    return 0;
}

#include "support/test_helpers.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pack/half_float.hpp"
#include "noc/pack/model_spill.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

using namespace noc;
namespace fs = std::filesystem;

namespace {

using Bytes = std::vector<std::uint8_t>;

// Byte offsets the tests patch (see the layout comment in nocpack.cpp).
constexpr std::size_t kTable = 64, kEntry = 32;
enum { kConf, kGlyp, kMask, kParm, kFont };
const char* const kTags[] = {"CONF", "GLYP", "MASK", "PARM", "FONT"};
constexpr std::size_t kConfLevels = 0, kConfBase = 8, kConfScale = 12, kConfTexture = 32,
                      kConfGlyphs = 60, kConfName = 64;

NocPack sample_pack() {
    NocPack p;
    p.font_name = "Test-Regular";
    p.font_family = "Test Sans";
    p.units_per_em = 2048;
    p.texture_size = 64;
    p.margin = 4.5;
    p.spread = 3.25;
    p.notes = {{"iterations", "2000"}, {"batch", "4096"}, {"seed", "7"}, {"empty", ""}};
    // Training settings unlike the defaults, so a field read into the wrong place shows.
    p.has_training = true;
    TrainSettings& t = p.training;
    t.iterations = 2000;
    t.batch = 4096;
    t.lr = 0.02;
    t.lr_decay = 0.5;
    t.decay_every = 700;
    t.adam.beta1 = 0.8;
    t.adam.beta2 = 0.95;
    t.adam.eps = 1e-12;
    t.huber_beta = 0.5;
    t.seed = 0x123456789ull;
    t.frac_centres = 0.7;
    t.frac_near = 0.2;
    t.samples.near = 1000;
    t.samples.band = 500;
    t.samples.near_offset = 0.25;
    // The font's identity and a stand-in for its file (the pack stores bytes, never parses them).
    p.has_font_identity = true;
    p.font.style = "Bold Italic";
    p.font.postscript_name = "Test-BoldItalic";
    p.font.face_index = 3;
    p.font.ascender = 1854;
    p.font.descender = -434.5;
    p.font.line_gap = 67;
    p.font.line_height = 2355.5;
    p.font.underline_position = -292;
    p.font.underline_thickness = 150.25;
    p.font.file_size = 1001;
    for (std::size_t i = 0; i < p.font.sha256.size(); ++i)
        p.font.sha256[i] = static_cast<std::uint8_t>(0xA0 + i);
    p.font_file.resize(1001);
    for (std::size_t i = 0; i < p.font_file.size(); ++i)
        p.font_file[i] = static_cast<std::uint8_t>(i * 7 + 3);
    // A character, one past the BMP, and a glyph without a code point (a ligature).
    const std::uint32_t cps[] = {'A', 0x1F600, kNoCodepoint};
    for (std::uint32_t i = 0; i < 3; ++i) {
        PackGlyph g;
        g.codepoint = cps[i];
        g.glyph_index = 10 + 7 * i;
        g.fit_scale = 0.0234375 + i * 0.001;
        g.fit_offset_x = 4.0 - i * 0.5;
        g.fit_offset_y = 12.125 + i;
        g.advance = 1366 + i;
        g.bearing_x = -3.0 * i;
        g.bearing_y = 1409.5;
        g.width = 1200 - 100.0 * i;
        g.height = 1409 + 0.25 * i;
        p.glyphs.push_back(g);
    }
    std::mt19937 rng(1234);
    std::uniform_int_distribution<int> state(0, 2);
    p.masks.resize(3u * 64 * 64);
    for (std::uint8_t& m : p.masks)
        m = static_cast<std::uint8_t>(state(rng));
    std::uniform_real_distribution<float> value(-2.0f, 2.0f);
    p.params.resize(CacheBufferLayout(p.config, 3).total_floats());
    for (float& v : p.params)
        v = value(rng);
    p.params[1] = -0.0f; // the sign of zero must survive too
    p.params[2] = std::numeric_limits<float>::denorm_min();
    return p;
}

Bytes read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const fs::path& path, const Bytes& b) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    REQUIRE(out.good());
}

std::uint32_t get_u32(const Bytes& b, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= static_cast<std::uint32_t>(b.at(at + i)) << (8 * i);
    return v;
}
std::uint64_t get_u64(const Bytes& b, std::size_t at) {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
        v |= static_cast<std::uint64_t>(b.at(at + i)) << (8 * i);
    return v;
}
void put_u32(Bytes& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
        b.at(at + i) = static_cast<std::uint8_t>(v >> (8 * i));
}
void put_u64(Bytes& b, std::size_t at, std::uint64_t v) {
    for (int i = 0; i < 8; ++i)
        b.at(at + i) = static_cast<std::uint8_t>(v >> (8 * i));
}
void put_f64(Bytes& b, std::size_t at, double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    put_u64(b, at, u);
}

std::size_t section_offset(const Bytes& b, int s) {
    return static_cast<std::size_t>(get_u64(b, kTable + kEntry * s + 8));
}
std::size_t section_length(const Bytes& b, int s) {
    return static_cast<std::size_t>(get_u64(b, kTable + kEntry * s + 16));
}

// A CRC-32 of our own (the zlib polynomial), so the tests check the format, not zlib's use.
std::uint32_t crc32_of(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

// After patching, make the checksums right again so only the patched value is wrong. Sections
// whose table entry no longer points inside the file keep their CRC.
void fix_crcs(Bytes& b) {
    put_u32(b, 28, 0);
    put_u32(b, 28, crc32_of(b.data(), 64));
    const int sections = get_u32(b, 8) >= 3 ? 5 : 4;
    for (int s = 0; s < sections && kTable + kEntry * (s + 1) <= b.size(); ++s) {
        std::uint64_t off = get_u64(b, kTable + kEntry * s + 8);
        std::uint64_t len = get_u64(b, kTable + kEntry * s + 16);
        if (off <= b.size() && len <= b.size() - off)
            put_u32(b, kTable + kEntry * s + 24,
                    crc32_of(b.data() + off, static_cast<std::size_t>(len)));
    }
}

// read_nocpack must throw PackFormat naming the file (and `mentions`, when given); anything
// else, an std::exception other than noc::Error included, fails the test.
void check_rejected(const fs::path& file, const std::string& mentions = "") {
    INFO("file " << file.string() << ", expecting '" << mentions << "'");
    bool threw = false;
    try {
        read_nocpack(file.string());
    } catch (const Error& e) {
        threw = true;
        std::string msg = e.what();
        INFO("message: " << msg);
        CHECK(e.kind() == ErrorKind::PackFormat);
        CHECK_THAT(msg, Catch::Contains(file.string()));
        if (!mentions.empty()) CHECK_THAT(msg, Catch::Contains(mentions));
    } catch (const std::exception& e) {
        threw = true;
        FAIL_CHECK("unexpected exception: " << e.what());
    }
    CHECK(threw);
}

// Writes `b` to a file, patched by `patch` and with its checksums fixed, and checks it is
// rejected.
template <class Patch>
void check_patched(const fs::path& dir, const Bytes& good, const std::string& mentions, Patch patch,
                   bool fix = true) {
    Bytes b = good;
    patch(b);
    if (fix) fix_crcs(b);
    fs::path file = dir / "patched.nocpack";
    write_bytes(file, b);
    check_rejected(file, mentions);
}

void check_equal(const NocPack& a, const NocPack& b) {
    CHECK(a.config == b.config);
    CHECK(a.font_name == b.font_name);
    CHECK(a.font_family == b.font_family);
    CHECK(a.units_per_em == b.units_per_em);
    CHECK(a.texture_size == b.texture_size);
    CHECK(a.margin == b.margin);
    CHECK(a.spread == b.spread);
    CHECK(a.notes == b.notes);
    CHECK(a.has_training == b.has_training);
    CHECK(a.has_font_identity == b.has_font_identity);
    if (a.has_font_identity && b.has_font_identity) {
        const PackFontIdentity &x = a.font, &y = b.font;
        CHECK(x.style == y.style);
        CHECK(x.postscript_name == y.postscript_name);
        CHECK(x.face_index == y.face_index);
        CHECK(x.ascender == y.ascender);
        CHECK(x.descender == y.descender);
        CHECK(x.line_gap == y.line_gap);
        CHECK(x.line_height == y.line_height);
        CHECK(x.underline_position == y.underline_position);
        CHECK(x.underline_thickness == y.underline_thickness);
        CHECK(x.file_size == y.file_size);
        CHECK(x.sha256 == y.sha256);
    }
    CHECK(a.font_file == b.font_file);
    if (a.has_training && b.has_training) {
        const TrainSettings &x = a.training, &y = b.training;
        CHECK(x.iterations == y.iterations);
        CHECK(x.batch == y.batch);
        CHECK(x.lr == y.lr);
        CHECK(x.lr_decay == y.lr_decay);
        CHECK(x.decay_every == y.decay_every);
        CHECK(x.adam.beta1 == y.adam.beta1);
        CHECK(x.adam.beta2 == y.adam.beta2);
        CHECK(x.adam.eps == y.adam.eps);
        CHECK(x.huber_beta == y.huber_beta);
        CHECK(x.seed == y.seed);
        CHECK(x.frac_centres == y.frac_centres);
        CHECK(x.frac_near == y.frac_near);
        CHECK(x.samples.near == y.samples.near);
        CHECK(x.samples.band == y.samples.band);
        CHECK(x.samples.near_offset == y.samples.near_offset);
    }
    REQUIRE(a.glyphs.size() == b.glyphs.size());
    for (std::size_t i = 0; i < a.glyphs.size(); ++i) {
        const PackGlyph &x = a.glyphs[i], &y = b.glyphs[i];
        CHECK(x.codepoint == y.codepoint);
        CHECK(x.glyph_index == y.glyph_index);
        CHECK(x.fit_scale == y.fit_scale);
        CHECK(x.fit_offset_x == y.fit_offset_x);
        CHECK(x.fit_offset_y == y.fit_offset_y);
        CHECK(x.advance == y.advance);
        CHECK(x.bearing_x == y.bearing_x);
        CHECK(x.bearing_y == y.bearing_y);
        CHECK(x.width == y.width);
        CHECK(x.height == y.height);
    }
    CHECK(a.masks == b.masks);
    CHECK(a.storage == b.storage);
    REQUIRE(a.params.size() == b.params.size());
    if (!a.params.empty())
        CHECK(std::memcmp(a.params.data(), b.params.data(), a.params.size() * sizeof(float)) == 0);
}

// A valid file's bytes, written by write_nocpack.
Bytes good_bytes(const fs::path& dir) {
    fs::path file = dir / "good.nocpack";
    write_nocpack(file.string(), sample_pack());
    return read_bytes(file);
}

} // namespace

TEST_CASE("nocpack round trip is bit-exact", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-roundtrip");
    NocPack a = sample_pack();
    fs::path file = d / "a.nocpack";
    write_nocpack(file.string(), a);
    check_equal(a, read_nocpack(file.string()));

    // The layout itself: magic, little-endian fields, 256-byte aligned payloads.
    Bytes b = read_bytes(file);
    REQUIRE(b.size() >= 256);
    CHECK(std::memcmp(b.data(), "NOCPACK\0", 8) == 0);
    CHECK(get_u32(b, 8) == 3);
    CHECK(get_u32(b, 12) == 64);
    CHECK(get_u64(b, 16) == b.size());
    CHECK(get_u32(b, 24) == 5);
    for (int s = 0; s < 5; ++s) {
        CHECK(std::memcmp(b.data() + kTable + kEntry * s, kTags[s], 4) == 0);
        CHECK(section_offset(b, s) % 256 == 0);
    }
    CHECK(section_length(b, kGlyp) == 3 * 72);
    CHECK(section_length(b, kMask) == a.masks.size());
    CHECK(section_length(b, kParm) == a.params.size() * 4);
    // FONT: flag, "Bold Italic", "Test-BoldItalic", face, 6 metrics, size, SHA-256, embedded
    // flag, the file.
    CHECK(section_length(b, kFont) == 4 + (4 + 11) + (4 + 15) + 4 + 6 * 8 + 8 + 32 + 4 + 1001);
    CHECK(section_offset(b, kFont) + section_length(b, kFont) == b.size());
    CHECK(get_u32(b, section_offset(b, kFont)) == 1);
    CHECK(b[b.size() - 1001] == a.font_file[0]);
    CHECK(get_u32(b, section_offset(b, kGlyp) + 2 * 72) == 0xFFFFFFFFu); // no code point
    std::uint32_t bits;
    std::memcpy(&bits, &a.params[0], 4);
    CHECK(get_u32(b, section_offset(b, kParm)) == bits);
    CHECK(get_u32(b, section_offset(b, kGlyp)) == 'A');

    // Another config, no glyphs and no strings round-trip as well.
    NocPack e;
    e.config.levels = 3;
    e.config.hidden = 32;
    e.config.hidden_layers = 1;
    e.config.per_level_scale = 1.25;
    e.units_per_em = 1000;
    e.texture_size = 1;
    e.margin = 0;
    CHECK(CacheBufferLayout(e.config, 0).total_floats() == 0);
    write_nocpack((d / "empty.nocpack").string(), e);
    check_equal(e, read_nocpack((d / "empty.nocpack").string()));
    // The identity without the font file (noc bake --no-embed-font).
    NocPack n = sample_pack();
    n.font_file.clear();
    write_nocpack((d / "no-font.nocpack").string(), n);
    NocPack r = read_nocpack((d / "no-font.nocpack").string());
    CHECK(r.has_font_identity);
    CHECK(r.font_file.empty());
    check_equal(n, r);
    CHECK(fs::file_size(d / "no-font.nocpack") == fs::file_size(file) - 1001);
}

// A file of format version 1 or 2, written here byte by byte from the payloads of a version-3
// file (the fixture writer of the old formats): CONF, GLYP, MASK and PARM are the same in all
// versions, except that version 1 has no training block at the end of CONF; neither has FONT.
Bytes old_version_file(const Bytes& v3, std::uint32_t version) {
    Bytes payload[4];
    for (int s = 0; s < 4; ++s) {
        auto at = v3.begin() + static_cast<std::ptrdiff_t>(section_offset(v3, s));
        payload[s].assign(at, at + static_cast<std::ptrdiff_t>(section_length(v3, s)));
    }
    if (version == 1) {
        REQUIRE(get_u32(payload[kConf], payload[kConf].size() - 4) == 0); // "no training"
        payload[kConf].resize(payload[kConf].size() - 4);
    }
    Bytes f(kTable + 4 * kEntry, 0);
    std::memcpy(f.data(), "NOCPACK\0", 8);
    put_u32(f, 8, version);
    put_u32(f, 12, 64);
    put_u32(f, 24, 4);
    for (int s = 0; s < 4; ++s) {
        f.resize((f.size() + 255) / 256 * 256, 0);
        std::size_t e = kTable + kEntry * s;
        std::memcpy(f.data() + e, kTags[s], 4);
        put_u64(f, e + 8, f.size());
        put_u64(f, e + 16, payload[s].size());
        f.insert(f.end(), payload[s].begin(), payload[s].end());
    }
    put_u64(f, 16, f.size());
    fix_crcs(f);
    return f;
}

// sample_pack() as an old version can hold it: no identity, every glyph with a code point.
NocPack old_sample_pack(bool training) {
    NocPack a = sample_pack();
    a.has_training = training;
    a.has_font_identity = false;
    a.font = {};
    a.font_file.clear();
    a.glyphs[2].codepoint = 'g';
    return a;
}

TEST_CASE("nocpack: version 1 and 2 files still read", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-version1");
    for (std::uint32_t version : {1u, 2u}) {
        INFO("version " << version);
        NocPack a = old_sample_pack(version == 2);
        write_nocpack((d / "v3.nocpack").string(), a);
        Bytes b = old_version_file(read_bytes(d / "v3.nocpack"), version);
        write_bytes(d / "old.nocpack", b);
        NocPack r = read_nocpack((d / "old.nocpack").string());
        CHECK_FALSE(r.has_font_identity);
        CHECK(r.font_file.empty());
        check_equal(a, r);
        // Written again, it is a version-3 file with the same content.
        write_nocpack((d / "again.nocpack").string(), r);
        CHECK(get_u32(read_bytes(d / "again.nocpack"), 8) == 3);
        check_equal(a, read_nocpack((d / "again.nocpack").string()));
    }
    // A version-1 file with the version-2 flag left in is rejected, not misread.
    NocPack a = old_sample_pack(false);
    write_nocpack((d / "v3.nocpack").string(), a);
    Bytes b = old_version_file(read_bytes(d / "v3.nocpack"), 2);
    put_u32(b, 8, 1);
    fix_crcs(b);
    write_bytes(d / "v1-extra.nocpack", b);
    check_rejected(d / "v1-extra.nocpack", "unexpected bytes");
    // "No code point" is a version-3 value: in an older file it is a bad codepoint.
    a.glyphs[2].codepoint = kNoCodepoint;
    write_nocpack((d / "v3.nocpack").string(), a);
    write_bytes(d / "v2-none.nocpack", old_version_file(read_bytes(d / "v3.nocpack"), 2));
    check_rejected(d / "v2-none.nocpack", "codepoint");
    // A version-3 header over a version-2 body (4 sections) is refused by its section count.
    Bytes v2 = old_version_file(read_bytes(d / "v3.nocpack"), 2);
    put_u32(v2, 8, 3);
    fix_crcs(v2);
    write_bytes(d / "v3-short.nocpack", v2);
    check_rejected(d / "v3-short.nocpack", "4 sections, version 3 has 5");
}

TEST_CASE("nocpack: truncated or extended files are rejected", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-truncated");
    Bytes good = good_bytes(d);
    std::size_t parm = section_offset(good, kParm) + section_length(good, kParm) / 2;
    for (std::size_t n : {std::size_t{0}, std::size_t{10}, std::size_t{63}, std::size_t{64 + 16},
                          std::size_t{300}, parm, good.size() - 1}) {
        INFO("truncated to " << n << " bytes");
        fs::path file = d / "cut.nocpack";
        write_bytes(file, Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n)));
        check_rejected(file, "truncated");
    }
    Bytes longer = good;
    longer.push_back(0);
    write_bytes(d / "long.nocpack", longer);
    check_rejected(d / "long.nocpack", "trailing bytes");
}

TEST_CASE("nocpack: a flipped byte is caught by a checksum", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-flipped");
    Bytes good = good_bytes(d);
    for (int s = 0; s < 5; ++s) {
        for (std::size_t at :
             {std::size_t{0}, section_length(good, s) / 2, section_length(good, s) - 1}) {
            INFO("section " << kTags[s] << " byte " << at);
            check_patched(
                d, good, std::string("section ") + kTags[s] + ": checksum mismatch",
                [&](Bytes& b) { b[section_offset(good, s) + at] ^= 0x10; }, false);
        }
    }
    // (Version and header size are checked before the CRC: they say how to read the rest.)
    for (std::size_t at : {16, 20, 24, 28, 40, 63}) {
        INFO("header byte " << at);
        check_patched(
            d, good, "checksum", [&](Bytes& b) { b[at] ^= 0x01; }, false);
    }
    // The table's CRC fields, and any byte of the table, are checked too.
    check_patched(
        d, good, "section MASK: checksum mismatch",
        [](Bytes& b) { b[kTable + kEntry * kMask + 24] ^= 0x80; }, false);
    for (std::size_t at = kTable; at < kTable + 5 * kEntry; ++at) {
        INFO("table byte " << at);
        check_patched(
            d, good, "", [&](Bytes& b) { b[at] ^= 0x04; }, false);
    }
    // A padding byte between sections.
    check_patched(d, good, "padding", [&](Bytes& b) { b[section_offset(good, kGlyp) - 1] = 1; });
}

TEST_CASE("nocpack: wrong magic and other versions are rejected", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-version");
    Bytes good = good_bytes(d);
    check_patched(d, good, "magic", [](Bytes& b) { b[0] = 'X'; });
    check_patched(d, good, "magic", [](Bytes& b) { b[7] = '!'; });
    check_patched(d, good, "format version 5, this noc reads versions 1 to 4",
                  [](Bytes& b) { put_u32(b, 8, 5); });
    check_patched(d, good, "format version 0", [](Bytes& b) { put_u32(b, 8, 0); });
    check_patched(d, good, "header size", [](Bytes& b) { put_u32(b, 12, 65); });
    check_patched(d, good, "reserved", [](Bytes& b) { b[50] = 1; });
}

TEST_CASE("nocpack: hostile files are rejected without crashing", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-hostile");
    Bytes good = good_bytes(d);
    const std::size_t conf = section_offset(good, kConf);
    const std::size_t glyp = section_offset(good, kGlyp);
    const std::size_t mask = section_offset(good, kMask);
    const std::size_t parm = section_offset(good, kParm);
    auto conf_u32 = [&](std::size_t field, std::uint32_t v) {
        return [=](Bytes& b) { put_u32(b, conf + field, v); };
    };

    SECTION("header counts and sizes") {
        check_patched(d, good, "sections", [](Bytes& b) { put_u32(b, 24, 0xFFFFFFFFu); });
        check_patched(d, good, "sections", [](Bytes& b) { put_u32(b, 24, 3); });
        check_patched(d, good, "sections", [](Bytes& b) { put_u32(b, 24, 4); });
        check_patched(d, good, "truncated",
                      [](Bytes& b) { put_u64(b, 16, 0xFFFFFFFFFFFFFFFFull); });
        check_patched(d, good, "trailing bytes", [](Bytes& b) { put_u64(b, 16, 65); });
    }
    SECTION("section table") {
        for (int s = 0; s < 5; ++s) {
            std::size_t e = kTable + kEntry * s;
            check_patched(d, good, "past the end",
                          [=](Bytes& b) { put_u64(b, e + 8, 0xFFFFFFFFFFFFFF00ull); });
            check_patched(d, good, "past the end",
                          [=](Bytes& b) { put_u64(b, e + 16, 0xFFFFFFFFFFFFFFFFull); });
            check_patched(d, good, "past the end", [=](Bytes& b) {
                put_u64(b, e + 8, 0xFFFFFFFFFFFFFF00ull);
                put_u64(b, e + 16, 0x200); // offset + length wraps around to a small number
            });
            check_patched(d, good, "past the end", [=](Bytes& b) {
                put_u64(b, e + 8, b.size());
                put_u64(b, e + 16, 1);
            });
        }
        check_patched(d, good, "overlaps", [=](Bytes& b) { put_u64(b, kTable + 8, 0); });
        check_patched(d, good, "overlaps",
                      [=](Bytes& b) { put_u64(b, kTable + kEntry * kParm + 8, mask); });
        check_patched(d, good, "is not MASK",
                      [](Bytes& b) { std::memcpy(b.data() + kTable + kEntry * kMask, "PARM", 4); });
        check_patched(d, good, "flags",
                      [](Bytes& b) { put_u32(b, kTable + kEntry * kGlyp + 4, 1); });
        // PARM's storage flags need version 4.
        check_patched(d, good, "not allowed in version 3",
                      [](Bytes& b) { put_u32(b, kTable + kEntry * kParm + 4, 1); });
    }
    SECTION("CONF values") {
        check_patched(d, good, "glyph count", conf_u32(kConfGlyphs, 0xFFFFFFFFu));
        check_patched(d, good, "glyph count", conf_u32(kConfGlyphs, 1000001));
        check_patched(d, good, "section GLYP", conf_u32(kConfGlyphs, 4));
        check_patched(d, good, "section GLYP", conf_u32(kConfGlyphs, 0));
        check_patched(d, good, "texture size", conf_u32(kConfTexture, 0xFFFFFFFFu));
        check_patched(d, good, "texture size", conf_u32(kConfTexture, 0));
        check_patched(d, good, "section MASK", conf_u32(kConfTexture, 65));
        check_patched(d, good, "levels", conf_u32(kConfLevels, 1000));
        check_patched(d, good, "levels", conf_u32(kConfLevels, 0x80000000u));
        // A valid-looking config whose finest level is 4096 * 4^15 cells: must not overflow.
        check_patched(d, good, "resolution", [=](Bytes& b) {
            put_u32(b, conf + kConfLevels, 16);
            put_u32(b, conf + kConfBase, 4096);
            put_f64(b, conf + kConfScale, 4.0);
        });
        check_patched(d, good, "per-level scale", [=](Bytes& b) {
            put_f64(b, conf + kConfScale, std::numeric_limits<double>::quiet_NaN());
        });
        check_patched(d, good, "spread", [=](Bytes& b) {
            put_f64(b, conf + 44, std::numeric_limits<double>::infinity());
        });
        check_patched(d, good, "units per em", [=](Bytes& b) { put_f64(b, conf + 52, -1.0); });
        check_patched(d, good, "margin", [=](Bytes& b) { put_f64(b, conf + 36, -0.5); });
        // A config that is valid but not the one the params were laid out for.
        check_patched(d, good, "section PARM", conf_u32(4, 3));
        // Untrusted strings: the font name is looked up as a file beside the pack, and every
        // string is printed (same lengths as "Test-Regular" and "Test Sans").
        check_patched(d, good, "not a plain file name", [=](Bytes& b) {
            std::memcpy(b.data() + conf + kConfName + 4, "../../victim", 12);
        });
        check_patched(d, good, "control characters", [=](Bytes& b) {
            std::memcpy(b.data() + conf + kConfName + 4 + 12 + 4, "Te\x1b[31ms!", 9);
        });
        check_patched(d, good, "font name", conf_u32(kConfName, 0xFFFFFFFFu));
        check_patched(d, good, "font name", conf_u32(kConfName, 4097));
        check_patched(d, good, "truncated", conf_u32(kConfName, 1000));
        std::size_t settings = kConfName + 4 + 12 + 4 + 9; // "Test-Regular", "Test Sans"
        check_patched(d, good, "notes", conf_u32(settings, 0xFFFFFFFFu));
        check_patched(d, good, "section CONF", conf_u32(settings, 200));
        check_patched(d, good, "note key", conf_u32(settings + 4, 0xFFFFFFF0u));
        // One note fewer: the last note's key length is read as the training flag.
        check_patched(d, good, "training flag 5", conf_u32(settings, 3));
        // The training block: its flag, then fields checked like TrainSettings::validate.
        std::size_t training = settings + 4 + 22 + 17 + 13 + 13; // after the four notes
        check_patched(d, good, "unexpected bytes", conf_u32(training, 0));
        check_patched(d, good, "training flag", conf_u32(training, 2));
        check_patched(d, good, "iterations", conf_u32(training + 4, 0xFFFFFFFFu));
        check_patched(d, good, "batch", conf_u32(training + 8, 7));
        check_patched(d, good, "learning-rate", [=](Bytes& b) {
            put_f64(b, conf + training + 12, std::numeric_limits<double>::quiet_NaN());
        });
    }
    SECTION("GLYP values") {
        check_patched(d, good, "codepoint", [=](Bytes& b) { put_u32(b, glyp + 72, 0x110000); });
        check_patched(d, good, "codepoint", [=](Bytes& b) { put_u32(b, glyp, 0xFFFFFFFEu); });
        check_patched(d, good, "fit scale", [=](Bytes& b) { put_f64(b, glyp + 8, 0.0); });
        // Finite but absurd: arithmetic on it would overflow into NaN and bad integer casts.
        check_patched(d, good, "fit scale out of range",
                      [=](Bytes& b) { put_f64(b, glyp + 8, 1e300); });
        check_patched(d, good, "beyond 1e9", [=](Bytes& b) { put_f64(b, glyp + 16, -1e12); });
        check_patched(d, good, "non-finite", [=](Bytes& b) {
            put_f64(b, glyp + 2 * 72 + 40, std::numeric_limits<double>::quiet_NaN());
        });
    }
    SECTION("MASK and PARM values") {
        check_patched(d, good, "mask", [=](Bytes& b) { b[mask + 1000] = 7; });
        check_patched(d, good, "mask",
                      [=](Bytes& b) { b[mask + section_length(good, kMask) - 1] = 3; });
        check_patched(d, good, "not finite", [=](Bytes& b) { put_u32(b, parm + 40, 0x7FC00000u); });
        const std::size_t parm_end = parm + section_length(good, kParm);
        check_patched(d, good, "not finite",
                      [=](Bytes& b) { put_u32(b, parm_end - 4, 0xFF800000u); });
        // One float short, the file and table consistent with it: the last float becomes
        // padding before FONT, which stays where it is.
        REQUIRE((parm_end - 4 + 255) / 256 * 256 == section_offset(good, kFont));
        check_patched(d, good, "section PARM", [=](Bytes& b) {
            std::fill(b.begin() + static_cast<std::ptrdiff_t>(parm_end - 4),
                      b.begin() + static_cast<std::ptrdiff_t>(parm_end), 0);
            put_u64(b, kTable + kEntry * kParm + 16, section_length(b, kParm) - 4);
        });
    }
    SECTION("FONT values") {
        // Offsets in FONT (see the layout comment in nocpack.cpp) for sample_pack's strings.
        const std::size_t font = section_offset(good, kFont);
        const std::size_t style = font + 4, ps = style + 4 + 11, face = ps + 4 + 15;
        const std::size_t metrics = face + 4, size = metrics + 48, digest = size + 8;
        const std::size_t embedded = digest + 32;
        auto font_u32 = [&](std::size_t at, std::uint32_t v) {
            return [=](Bytes& b) { put_u32(b, at, v); };
        };
        check_patched(d, good, "identity flag", font_u32(font, 2));
        check_patched(d, good, "unexpected bytes after the font", font_u32(font, 0));
        check_patched(d, good, "font style", font_u32(style, 0xFFFFFFFFu));
        check_patched(d, good, "font style", font_u32(style, 5000));
        check_patched(d, good, "control characters", [=](Bytes& b) { b[style + 4 + 4] = 0x1b; });
        check_patched(d, good, "PostScript name", font_u32(ps, 4097));
        check_patched(d, good, "face index", font_u32(face, 65536));
        check_patched(d, good, "line metric", [=](Bytes& b) {
            put_f64(b, metrics + 8, std::numeric_limits<double>::quiet_NaN());
        });
        check_patched(d, good, "line metric", [=](Bytes& b) { put_f64(b, metrics + 40, 1e300); });
        // A huge size is refused before it sizes anything; a wrong one no longer fits.
        check_patched(d, good, "font file size",
                      [=](Bytes& b) { put_u64(b, size, 0xFFFFFFFFFFFFFFFFull); });
        check_patched(d, good, "font file size", [=](Bytes& b) { put_u64(b, size, 0); });
        check_patched(d, good, "font file size",
                      [=](Bytes& b) { put_u64(b, size, (std::uint64_t{256} << 20) + 1); });
        check_patched(d, good, "truncated", [=](Bytes& b) { put_u64(b, size, 1002); });
        check_patched(d, good, "unexpected bytes", [=](Bytes& b) { put_u64(b, size, 1000); });
        check_patched(d, good, "embedded flag", font_u32(embedded, 2));
        check_patched(d, good, "unexpected bytes", font_u32(embedded, 0));
        // A FONT section cut short inside the digest.
        check_patched(d, good, "section FONT", [=](Bytes& b) {
            b.resize(digest + 10);
            put_u64(b, 16, b.size());
            put_u64(b, kTable + kEntry * kFont + 16, digest + 10 - font);
        });
    }
    SECTION("random corruption with fixed checksums never crashes") {
        // Whatever the bytes, read_nocpack either returns or throws PackFormat.
        std::mt19937 rng(99);
        std::uniform_int_distribution<std::size_t> pos(0, glyp + 3 * 72 - 1);
        std::uniform_int_distribution<int> byte(0, 255);
        fs::path file = d / "fuzz.nocpack";
        int rejected = 0;
        for (int i = 0; i < 300; ++i) {
            Bytes b = good;
            for (int k = 0; k < 1 + i % 4; ++k)
                b[pos(rng)] = static_cast<std::uint8_t>(byte(rng));
            fix_crcs(b);
            write_bytes(file, b);
            try {
                read_nocpack(file.string());
            } catch (const Error& e) {
                ++rejected;
                INFO(e.what());
                CHECK(e.kind() == ErrorKind::PackFormat);
            } catch (const std::exception& e) {
                FAIL_CHECK("unexpected exception: " << e.what());
            }
        }
        CHECK(rejected > 0);
    }
}

TEST_CASE("nocpack: write_nocpack and check_nocpack reject inconsistent packs", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-invalid");
    std::string file = (d / "x.nocpack").string();
    auto check_invalid = [&](NocPack p, const std::string& mentions) {
        INFO("expecting '" << mentions << "'");
        try {
            write_nocpack(file, p);
            FAIL_CHECK("no error");
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::InvalidArgument);
            CHECK_THAT(std::string(e.what()), Catch::Contains(file) && Catch::Contains(mentions));
        }
        // The same pack in memory (Python's Pack.from_arrays), named by its label.
        try {
            check_nocpack(p, "in memory");
            FAIL_CHECK("check_nocpack: no error");
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::InvalidArgument);
            CHECK_THAT(std::string(e.what()),
                       Catch::StartsWith("in memory: ") && Catch::Contains(mentions));
        }
    };
    NocPack p = sample_pack();
    CHECK_NOTHROW(check_nocpack(p, "in memory"));
    NocPack half = p;
    half.storage.precision = ParamPrecision::Fp16;
    CHECK_NOTHROW(check_nocpack(half, "in memory"));
    half.params[2] = 70000.0f; // beyond fp16's range: fine as fp32, refused as fp16
    CHECK_THROWS_WITH(check_nocpack(half, "in memory"), Catch::Contains("fp16's range"));
    half.storage.precision = ParamPrecision::Fp32;
    CHECK_NOTHROW(check_nocpack(half, "in memory"));
    NocPack q = p;
    q.masks.pop_back();
    check_invalid(q, "masks");
    q = p;
    q.params.push_back(0);
    check_invalid(q, "params");
    q = p;
    q.config.levels = 1000;
    check_invalid(q, "levels");
    q = p;
    q.texture_size = 0;
    check_invalid(q, "texture size");
    q = p;
    q.texture_size = 4097;
    check_invalid(q, "texture size");
    q = p;
    q.masks[5] = 3;
    check_invalid(q, "mask");
    q = p;
    q.params[3] = std::numeric_limits<float>::infinity();
    check_invalid(q, "not finite");
    q = p;
    q.glyphs[1].codepoint = 0x110000;
    check_invalid(q, "codepoint");
    q = p;
    q.has_font_identity = false;
    check_invalid(q, "without the font's identity");
    q = p;
    q.font_file.pop_back();
    check_invalid(q, "embedded font file of 1000 bytes");
    q = p;
    q.font.face_index = 70000;
    check_invalid(q, "face index");
    q = p;
    q.font.line_gap = std::numeric_limits<double>::infinity();
    check_invalid(q, "line metric");
    q = p;
    q.font_name.assign(5000, 'x');
    check_invalid(q, "font name");
    CHECK_FALSE(fs::exists(file));
}

TEST_CASE("nocpack: a failed write keeps the previous file and leaves no temporary", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-atomic");
    NocPack a = sample_pack();
    std::string target = (d / "keep.nocpack").string();
    write_nocpack(target, a);

    NocPack bad = sample_pack();
    bad.params.pop_back();
    bad.font_name = "other";
    CHECK_THROWS_AS(write_nocpack(target, bad), Error); // inconsistent: nothing written
    try {
        write_nocpack((d / "no-such-dir" / "x.nocpack").string(), a);
        FAIL_CHECK("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Io);
        CHECK_THAT(std::string(e.what()), Catch::Contains("no-such-dir"));
    }
    // The target is a directory: the rename fails after the temporary was written.
    fs::create_directories(d / "dir.nocpack" / "x");
    try {
        write_nocpack((d / "dir.nocpack").string(), a);
        FAIL_CHECK("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Io);
        CHECK_THAT(std::string(e.what()), Catch::Contains("dir.nocpack"));
    }

    check_equal(a, read_nocpack(target));
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(d)) {
        ++entries;
        std::string name = entry.path().filename().string();
        INFO(name);
        CHECK((name == "keep.nocpack" || name == "dir.nocpack"));
    }
    CHECK(entries == 2);

    // Overwriting with a valid pack replaces the file.
    NocPack b = sample_pack();
    b.font_name = "Replaced";
    write_nocpack(target, b);
    CHECK(read_nocpack(target).font_name == "Replaced");
}

TEST_CASE("nocpack: a missing file is FileNotFound", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-missing");
    std::string file = (d / "absent.nocpack").string();
    try {
        read_nocpack(file);
        FAIL_CHECK("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::FileNotFound);
        CHECK_THAT(std::string(e.what()), Catch::Contains(file));
    }
    // A directory is not a pack file.
    check_rejected(d, "directory");
}

TEST_CASE("nocpack: names that are not plain file names are not written", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-names");
    for (const char* bad : {"../../victim", "/abs/path", "a/b", "..", "esc\x1b[2J"}) {
        NocPack p = sample_pack();
        p.font_name = bad;
        INFO(bad);
        CHECK_THROWS_AS(write_nocpack((d / "x.nocpack").string(), p), Error);
    }
    NocPack p = sample_pack();
    p.notes.push_back({"note", std::string("nul\0inside", 11)});
    CHECK_THROWS_WITH(write_nocpack((d / "x.nocpack").string(), p),
                      Catch::Contains("control characters"));
    CHECK_FALSE(fs::exists(d / "x.nocpack"));
}

TEST_CASE("nocpack: a huge file that is no pack is refused from its header", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-huge");
    fs::path f = d / "huge.nocpack";
    {
        std::ofstream out(f, std::ios::binary);
        out << "NOTAPACK and then six gigabytes of nothing";
    }
    fs::resize_file(f, std::uintmax_t{6} << 30); // sparse: costs no disk
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    check_rejected(f, "bad magic");
    getrusage(RUSAGE_SELF, &after);
    // Only the header was read: the peak memory grew by far less than the file's size.
    CHECK(after.ru_maxrss - before.ru_maxrss < 100 * 1024); // KiB
    fs::remove(f);
}

TEST_CASE("nocpack: fp16 and zlib storage round trip", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-storage");
    const NocPack plain = sample_pack();
    fs::path plain_file = d / "plain.nocpack";
    write_nocpack(plain_file.string(), plain);
    const std::size_t plain_parm = section_length(read_bytes(plain_file), kParm);

    for (ParamPrecision precision : {ParamPrecision::Fp32, ParamPrecision::Fp16})
        for (bool compressed : {false, true}) {
            INFO(param_precision_name(precision) << (compressed ? " zlib" : ""));
            NocPack a = plain;
            a.storage = {precision, compressed};
            fs::path file = d / "a.nocpack";
            write_nocpack(file.string(), a);
            const Bytes b = read_bytes(file);
            const std::uint32_t flags = get_u32(b, kTable + kEntry * kParm + 4);
            CHECK(flags == (precision == ParamPrecision::Fp16 ? 1u : 0u) + (compressed ? 2u : 0u));
            // Version 3 (byte for byte what older noc wrote) unless a flag needs 4.
            CHECK(get_u32(b, 8) == (flags != 0 ? 4u : 3u));
            if (!compressed)
                CHECK(section_length(b, kParm) ==
                      plain.params.size() * (precision == ParamPrecision::Fp16 ? 2 : 4));
            NocPack back = read_nocpack(file.string());
            // Everything as written, the parameters as the storage holds them.
            NocPack expected = a;
            expected.params = stored_params(a.params, precision);
            check_equal(expected, back);
            if (precision == ParamPrecision::Fp16) {
                for (std::size_t i = 0; i < a.params.size(); ++i)
                    CHECK(std::fabs(back.params[i] - a.params[i]) <=
                          std::fabs(a.params[i]) * (1.0f / 2048) + 6e-8f);
                CHECK(std::signbit(back.params[1])); // -0 stays -0
            }
            // Rewriting a pack read keeps its storage: the same bytes again.
            fs::path again = d / "again.nocpack";
            write_nocpack(again.string(), back);
            CHECK(read_bytes(again) == b);
        }
    (void)plain_parm;

    // Compression pays on parameters with structure (a trained model's zero hash entries).
    NocPack sparse = plain;
    for (std::size_t i = 0; i < sparse.params.size(); i += 2)
        sparse.params[i] = 0;
    sparse.storage.compressed = true;
    write_nocpack((d / "sparse.nocpack").string(), sparse);
    CHECK(section_length(read_bytes(d / "sparse.nocpack"), kParm) < plain_parm * 3 / 4);
}

// sample_pack() with `models` glyphs (records and masks repeated), parameters random.
NocPack many_glyph_pack(std::uint32_t models) {
    NocPack p = sample_pack();
    const std::size_t S2 = std::size_t(p.texture_size) * p.texture_size;
    for (std::uint32_t g = 3; g < models; ++g) {
        p.glyphs.push_back(p.glyphs[g % 3]);
        p.glyphs.back().glyph_index = 100 + g;
        p.masks.insert(p.masks.end(), p.masks.begin() + (g % 3) * S2,
                       p.masks.begin() + (g % 3 + 1) * S2);
    }
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> value(-1.0f, 1.0f);
    // Models scattered into the layout, which leaves the padding between them zero.
    const CacheBufferLayout layout(p.config, models);
    p.params.assign(layout.total_floats(), 0.0f);
    std::vector<float> model(layout.gather_model(0, p.params).size());
    for (std::uint32_t g = 0; g < models; ++g) {
        for (std::size_t i = 0; i < model.size(); ++i)
            model[i] = i % 3 == 0 ? value(rng) : 0.0f; // some structure for zlib
        layout.scatter_model(g, model, p.params);
    }
    return p;
}

TEST_CASE("nocpack: the first glyphs of a pack, streamed, are that pack", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-prefix");
    // 40 models: parameter sections of megabytes, past every chunk size of the writer.
    const NocPack whole = many_glyph_pack(40);
    const CacheBufferLayout all(whole.config, 40);
    for (std::uint32_t count : {0u, 1u, 17u, 40u})
        for (ParamPrecision precision : {ParamPrecision::Fp32, ParamPrecision::Fp16})
            for (bool compressed : {false, true}) {
                INFO(count << " glyphs, " << param_precision_name(precision)
                           << (compressed ? " zlib" : ""));
                NocPack a = whole;
                a.storage = {precision, compressed};
                // The prefix pack built the slow way: glyphs, masks and models copied.
                NocPack expected = a;
                const std::size_t S2 = std::size_t(a.texture_size) * a.texture_size;
                expected.glyphs.resize(count);
                expected.masks.resize(count * S2);
                const CacheBufferLayout part(a.config, count);
                expected.params.assign(part.total_floats(), 0.0f);
                for (std::uint32_t g = 0; g < count; ++g)
                    part.scatter_model(g, all.gather_model(g, a.params), expected.params);
                expected.notes.push_back({"partial", std::to_string(count) + "/40"});
                write_nocpack((d / "expected.nocpack").string(), expected);

                // The checkpoint's masks end after the glyphs done.
                NocPack running = a;
                running.masks.resize(count * S2);
                PendingOutput out((d / "prefix.nocpack").string());
                write_nocpack_prefix(out, running, count,
                                     {{"partial", std::to_string(count) + "/40"}});
                const Bytes b = read_bytes(d / "prefix.nocpack");
                const Bytes want = read_bytes(d / "expected.nocpack");
                const auto diff = std::mismatch(b.begin(), b.end(), want.begin(), want.end());
                INFO("first difference at byte " << (diff.first - b.begin()) << " of " << b.size()
                                                 << " and " << want.size());
                CHECK((diff.first == b.end() && diff.second == want.end()));
                NocPack back = read_nocpack((d / "prefix.nocpack").string());
                CHECK(back.glyphs.size() == count);
                CHECK(back.params == stored_params(expected.params, precision));
                if (compressed && precision == ParamPrecision::Fp32 && count == 40) {
                    // The streamed zlib section is what one-shot compression of the values gives.
                    Bytes raw(a.params.size() * 4);
                    std::memcpy(raw.data(), a.params.data(), raw.size()); // little-endian host
                    uLongf n = compressBound(static_cast<uLong>(raw.size()));
                    Bytes z(n);
                    REQUIRE(compress2(z.data(), &n, raw.data(), static_cast<uLong>(raw.size()),
                                      Z_DEFAULT_COMPRESSION) == Z_OK);
                    z.resize(n);
                    const std::uint64_t off = get_u64(b, kTable + kEntry * kParm + 8);
                    CHECK(std::equal(z.begin(), z.end(), b.begin() + off));
                    CHECK(section_length(b, kParm) == n);
                }
            }
    // Refused: more glyphs than the pack, masks short of the count.
    PendingOutput out((d / "bad.nocpack").string());
    CHECK_THROWS_WITH(write_nocpack_prefix(out, whole, 41, {}), Catch::Contains("first 41 glyphs"));
    NocPack short_masks = whole;
    short_masks.masks.resize(5 * 64 * 64);
    CHECK_THROWS_WITH(write_nocpack_prefix(out, short_masks, 6, {}), Catch::Contains("masks hold"));
    CHECK_FALSE(fs::exists(d / "bad.nocpack"));
}

TEST_CASE("nocpack: models read back from a bake's spill write the same pack", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-spill");
    const NocPack whole = many_glyph_pack(40);
    const CacheBufferLayout all(whole.config, 40);
    const std::string spill_for = (d / "out.nocpack").string();
    // The spill's file has no name: nothing in the folder is the output's or its scratch file's.
    auto named_for_out = [&] {
        int n = 0;
        for (const fs::directory_entry& e : fs::directory_iterator(d))
            n += e.path().filename().string().find("out.") != std::string::npos;
        return n;
    };
    {
        // Groups of uneven sizes, as a bake (and a resumed one) appends them.
        ModelSpill spill(spill_for, whole.config);
        CHECK(named_for_out() == 0);
        std::uint32_t at = 0;
        for (std::uint32_t n : {7u, 7u, 1u, 13u, 12u}) {
            const CacheBufferLayout part(whole.config, n);
            std::vector<float> params(part.total_floats(), 0.0f);
            for (std::uint32_t g = 0; g < n; ++g)
                part.scatter_model(g, all.gather_model(at + g, whole.params), params);
            spill.append(part, params);
            at += n;
        }
        REQUIRE(spill.models() == 40);
        // Every component's runs across group boundaries are the layout's.
        for (std::size_t c = 0; c < all.components().size(); ++c) {
            const CblComponent& comp = all.components()[c];
            std::vector<float> run(std::size_t(comp.stride) * 30);
            spill.read(c, 5, 30, run.data());
            CHECK(std::equal(run.begin(), run.end(),
                             whole.params.begin() + comp.offset + std::size_t(comp.stride) * 5));
        }
        CHECK_THROWS_WITH(spill.read(0, 39, 2, nullptr), Catch::Contains("of 40 asked for"));
        const ParamReader reader = [&](std::size_t c, std::uint32_t first, std::uint32_t n,
                                       float* dst) { spill.read(c, first, n, dst); };
        for (std::uint32_t count : {14u, 40u})
            for (ParamPrecision precision : {ParamPrecision::Fp32, ParamPrecision::Fp16})
                for (bool compressed : {false, true}) {
                    INFO(count << " glyphs, " << param_precision_name(precision)
                               << (compressed ? " zlib" : ""));
                    NocPack a = whole;
                    a.storage = {precision, compressed};
                    PendingOutput want_file((d / "memory.nocpack").string());
                    write_nocpack_prefix(want_file, a, count, {{"partial", "x"}});
                    a.params.clear();
                    PendingOutput got_file((d / "spill.nocpack").string());
                    write_nocpack_prefix(got_file, a, count, {{"partial", "x"}}, reader);
                    const Bytes got = read_bytes(d / "spill.nocpack");
                    const Bytes want = read_bytes(d / "memory.nocpack");
                    CHECK((got.size() == want.size() &&
                           std::equal(got.begin(), got.end(), want.begin())));
                }
        // A bad parameter met while streaming leaves no file; models in memory and a reader both
        // are refused.
        NocPack a = whole;
        a.params.clear();
        const ParamReader poisoned = [&](std::size_t c, std::uint32_t first, std::uint32_t n,
                                         float* dst) {
            spill.read(c, first, n, dst);
            if (c == 1) dst[3] = std::nanf("");
        };
        {
            PendingOutput out((d / "poisoned.nocpack").string());
            CHECK_THROWS_WITH(write_nocpack_prefix(out, a, 40, {}, poisoned),
                              Catch::Contains("is not finite"));
        }
        CHECK_FALSE(fs::exists(d / "poisoned.nocpack"));
        PendingOutput out((d / "both.nocpack").string());
        CHECK_THROWS_WITH(write_nocpack_prefix(out, whole, 40, {}, reader),
                          Catch::Contains("both in the pack and from a reader"));
        CHECK(named_for_out() == 0);
        CHECK(spill.label().find(spill_for) != std::string::npos);
    }
    CHECK(named_for_out() == 0);
}

TEST_CASE("nocpack: bad fp16 and zlib payloads are rejected", "[nocpack]") {
    fs::path d = test::scratch_dir("nocpack-storage-bad");
    NocPack a = sample_pack();
    a.storage = {ParamPrecision::Fp16, true};
    fs::path file = d / "z.nocpack";
    write_nocpack(file.string(), a);
    const Bytes good = read_bytes(file);
    const std::size_t parm = section_offset(good, kParm);
    const std::size_t parm_len = section_length(good, kParm);
    const std::size_t parm_flags = kTable + kEntry * kParm + 4;

    // A corrupt stream (checksums fixed, so zlib is what must notice).
    check_patched(d, good, "zlib stream is corrupt", [=](Bytes& b) { b[parm + 2] ^= 0xFF; });
    check_patched(d, good, "zlib stream", [=](Bytes& b) { b[parm + parm_len / 2] ^= 0x5A; });
    // Flag the stream as fp32: it inflates to half the bytes the layout needs.
    check_patched(d, good, "inflates to", [=](Bytes& b) { put_u32(b, parm_flags, 2); });
    // An unknown flag bit.
    check_patched(d, good, "flags", [=](Bytes& b) { put_u32(b, parm_flags, 7); });
    // Uncompressed values must be exactly 2 (fp16) or 4 (fp32) bytes a parameter.
    NocPack h = sample_pack();
    h.storage = {ParamPrecision::Fp16, false};
    write_nocpack(file.string(), h);
    const Bytes half = read_bytes(file);
    check_patched(d, half, "fp32 values (", [=](Bytes& b) { put_u32(b, parm_flags, 0); });
    // A half infinity.
    check_patched(d, half, "not finite", [=](Bytes& b) {
        const std::size_t at = section_offset(b, kParm) + 2 * 5;
        b[at] = 0x00;
        b[at + 1] = 0x7C;
    });

    // The writer refuses a parameter fp16 cannot hold, naming it, and writes nothing.
    NocPack big = sample_pack();
    big.params[3] = 70000.0f;
    big.storage.precision = ParamPrecision::Fp16;
    fs::path none = d / "none.nocpack";
    CHECK_THROWS_WITH(write_nocpack(none.string(), big),
                      Catch::Contains("param 3") && Catch::Contains("fp16"));
    CHECK_FALSE(fs::exists(none));
    CHECK_THROWS_WITH(parse_param_precision("fp8"), Catch::Contains("fp8"));
}

namespace {

// A version-4 pack assembled from its five payloads (each at the next 256-byte boundary, the
// table and checksums right), so a test can declare what no writer would.
Bytes assemble_pack(const Bytes (&payload)[5], std::uint32_t parm_flags) {
    Bytes b(kTable + 5 * kEntry, 0);
    const char magic[8] = {'N', 'O', 'C', 'P', 'A', 'C', 'K', '\0'};
    std::memcpy(b.data(), magic, 8);
    put_u32(b, 8, 4);
    put_u32(b, 12, 64);
    put_u32(b, 24, 5);
    for (int s = 0; s < 5; ++s) {
        b.resize((b.size() + 255) / 256 * 256, 0);
        std::memcpy(b.data() + kTable + kEntry * s, kTags[s], 4);
        if (s == kParm) put_u32(b, kTable + kEntry * s + 4, parm_flags);
        put_u64(b, kTable + kEntry * s + 8, b.size());
        put_u64(b, kTable + kEntry * s + 16, payload[s].size());
        b.insert(b.end(), payload[s].begin(), payload[s].end());
    }
    put_u64(b, 16, b.size());
    fix_crcs(b);
    return b;
}

// The payloads of `pack` as write_nocpack stores them.
void payloads_of(const NocPack& pack, const fs::path& dir, Bytes (&payload)[5]) {
    const fs::path f = dir / "payloads.nocpack";
    write_nocpack(f.string(), pack);
    const Bytes b = read_bytes(f);
    for (int s = 0; s < 5; ++s)
        payload[s].assign(b.begin() + section_offset(b, s),
                          b.begin() + section_offset(b, s) + section_length(b, s));
}

// A zlib stream of `n` zero bytes, deflated a piece at a time (no buffer of n bytes).
Bytes deflated_zeros(std::size_t n) {
    z_stream z{};
    REQUIRE(deflateInit(&z, Z_BEST_COMPRESSION) == Z_OK);
    std::vector<std::uint8_t> zeros(1 << 16, 0), out(1 << 16);
    Bytes stream;
    std::size_t left = n;
    int rc = Z_OK;
    while (rc != Z_STREAM_END) {
        const std::size_t k = std::min(left, zeros.size());
        z.next_in = zeros.data();
        z.avail_in = static_cast<uInt>(k);
        left -= k;
        do {
            z.next_out = out.data();
            z.avail_out = static_cast<uInt>(out.size());
            rc = deflate(&z, left == 0 ? Z_FINISH : Z_NO_FLUSH);
            stream.insert(stream.end(), out.data(), out.data() + (out.size() - z.avail_out));
        } while (z.avail_out == 0);
    }
    deflateEnd(&z);
    return stream;
}

// parse_nocpack of `b` must throw PackFormat naming bomb.nocpack and all of `mentions`, and
// its peak memory must not grow by more than 64 MiB while it does.
void check_bomb_refused(const Bytes& b, const std::vector<std::string>& mentions) {
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    try {
        parse_nocpack(b.data(), b.size(), "bomb.nocpack");
        FAIL_CHECK("the pack was read");
    } catch (const Error& e) {
        const std::string msg = e.what();
        INFO("message: " << msg);
        CHECK(e.kind() == ErrorKind::PackFormat);
        CHECK_THAT(msg, Catch::StartsWith("bomb.nocpack: section "));
        CHECK(msg.find('\n') == std::string::npos);
        for (const std::string& m : mentions)
            CHECK_THAT(msg, Catch::Contains(m));
    } catch (const std::exception& e) {
        FAIL_CHECK("unexpected exception: " << e.what());
    }
    getrusage(RUSAGE_SELF, &after);
    CHECK(after.ru_maxrss - before.ru_maxrss < 64 * 1024); // KiB
}

} // namespace

TEST_CASE("nocpack: a model configuration is bounded by its parameter count", "[nocpack][limits]") {
    // Each field in range, the product not: 16 levels x 4 features of 2^24 entries (a
    // resolution of 4096 at every level hashes them all), the most `noc bake`'s options reach.
    ModelConfig c;
    c.levels = 16;
    c.features = 4;
    c.base_resolution = 4096;
    c.per_level_scale = 1.0;
    c.log2_table_size = 24;
    c.hidden = 256;
    c.hidden_layers = 8;
    REQUIRE(c.total_params() > (1u << 30));
    CHECK_THROWS_WITH(c.validate(),
                      Catch::Equals("model configuration: " + std::to_string(c.total_params()) +
                                    " parameters a model, more than the " +
                                    std::to_string(kMaxModelParams) +
                                    " allowed (fewer levels, features or table entries)"));
    // The default resolutions (16 x 1.5^l): 3 of the 16 levels hashed, still too many.
    ModelConfig hashed3 = c;
    hashed3.base_resolution = 16;
    hashed3.per_level_scale = 1.5;
    CHECK_THROWS_WITH(hashed3.validate(), Catch::Contains("parameters a model, more than"));
    // Up to the bound is fine: 3 levels of 2^24 entries (50 million parameters), and the large
    // model is far inside it.
    ModelConfig three = c;
    three.levels = 3;
    three.features = 1;
    three.hidden = 64;
    three.hidden_layers = 2;
    CHECK_NOTHROW(three.validate());
    CHECK_NOTHROW(large_model().validate());
    CHECK(std::uint64_t{large_model().total_params()} * 64 < kMaxModelParams);
}

TEST_CASE("nocpack: hostile parameter sizes are refused before anything is allocated",
          "[nocpack][limits]") {
    fs::path d = test::scratch_dir("nocpack-bombs");
    NocPack one = sample_pack();
    one.glyphs.resize(1);
    one.masks.resize(64 * 64);
    one.params.resize(CacheBufferLayout(one.config, 1).total_floats());
    one.storage = {ParamPrecision::Fp16, true};
    Bytes payload[5];
    payloads_of(one, d, payload);

    // A crafted record: one glyph of 16 levels x 4 features of 2^24 entries, 2^30 floats (the
    // reader would have inflated 2 GiB, then converted them into 4 GiB), with a 2 MiB stream,
    // long enough for zlib's own 1032:1 (not a valid stream: the bound comes first).
    {
        Bytes p[5] = {payload[0], payload[1], payload[2], Bytes(2 << 20, 0x55), payload[4]};
        put_u32(p[kConf], 0, 16);  // levels
        put_u32(p[kConf], 4, 4);   // features
        put_u32(p[kConf], 20, 24); // log2 table size
        check_bomb_refused(assemble_pack(p, 3), {"section CONF: model configuration",
                                                 "parameters a model, more than the 67108864"});
    }

    // A valid zlib stream of zeros that inflates past the bound on its length: 2,000 default
    // models (123 MB of fp32 values) from a stream of about 120 KB.
    {
        const std::uint32_t n = 2000;
        Bytes p[5] = {payload[0], {}, Bytes(n, 0), {}, payload[4]};
        put_u32(p[kConf], 32, 1); // texture size 1: a one-byte mask a glyph
        put_u32(p[kConf], kConfGlyphs, n);
        for (std::uint32_t g = 0; g < n; ++g)
            p[kGlyp].insert(p[kGlyp].end(), payload[kGlyp].begin(), payload[kGlyp].end());
        const std::uint64_t bytes = CacheBufferLayout(one.config, n).total_floats() * 4;
        p[kParm] = deflated_zeros(static_cast<std::size_t>(bytes));
        REQUIRE(bytes > 64 * p[kParm].size() + 65536);
        check_bomb_refused(assemble_pack(p, 2),
                           {"section PARM: a zlib stream of " + std::to_string(p[kParm].size()) +
                                " bytes claims the " + std::to_string(bytes) + " bytes",
                            "more than 64 times its length"});
        // The writer refuses what the reader would: those zeros are not written compressed.
        NocPack zeros = one;
        zeros.glyphs.assign(n, one.glyphs[0]);
        zeros.texture_size = 1;
        zeros.masks.assign(n, 0);
        zeros.params.assign(CacheBufferLayout(one.config, n).total_floats(), 0.0f);
        zeros.storage = {ParamPrecision::Fp32, true};
        CHECK_THROWS_WITH(write_nocpack((d / "zeros.nocpack").string(), zeros),
                          Catch::Contains("zeros.nocpack: the parameters' " +
                                          std::to_string(bytes) + " bytes compress to") &&
                              Catch::Contains("store them uncompressed"));
        CHECK_FALSE(fs::exists(d / "zeros.nocpack"));
        zeros.storage.compressed = false;
        write_nocpack((d / "zeros.nocpack").string(), zeros);
        CHECK(read_nocpack((d / "zeros.nocpack").string()).params.size() == zeros.params.size());
    }

    // A stream within the bound that holds one byte more than the parameters.
    {
        Bytes p[5] = {payload[0], payload[1], payload[2], {}, payload[4]};
        const std::size_t bytes = CacheBufferLayout(one.config, 1).total_floats() * 2;
        p[kParm] = deflated_zeros(bytes + 1);
        check_bomb_refused(assemble_pack(p, 3),
                           {"section PARM: the zlib stream holds more than the " +
                            std::to_string(bytes) + " bytes"});
        // Exactly the parameters' bytes read back, a chunk at a time.
        p[kParm] = deflated_zeros(bytes);
        const Bytes ok = assemble_pack(p, 3);
        CHECK(parse_nocpack(ok.data(), ok.size(), "ok.nocpack").params ==
              std::vector<float>(bytes / 2, 0.0f));
    }
}

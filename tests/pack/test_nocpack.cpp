#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <sys/resource.h>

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
enum { kConf, kGlyp, kMask, kParm };
constexpr std::size_t kConfLevels = 0, kConfBase = 8, kConfScale = 12, kConfTexture = 32,
                      kConfGlyphs = 60, kConfName = 64;

fs::path temp_dir(const std::string& sub) {
    fs::path d = fs::temp_directory_path() / "noc-pack-tests" / sub;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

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
    const std::uint32_t cps[] = {'A', 'g', 0x1F600};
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
    for (int s = 0; s < 4; ++s) {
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
    fs::path d = temp_dir("roundtrip");
    NocPack a = sample_pack();
    fs::path file = d / "a.nocpack";
    write_nocpack(file.string(), a);
    check_equal(a, read_nocpack(file.string()));

    // The layout itself: magic, little-endian fields, 256-byte aligned payloads.
    Bytes b = read_bytes(file);
    REQUIRE(b.size() >= 256);
    CHECK(std::memcmp(b.data(), "NOCPACK\0", 8) == 0);
    CHECK(get_u32(b, 8) == 2);
    CHECK(get_u32(b, 12) == 64);
    CHECK(get_u64(b, 16) == b.size());
    CHECK(get_u32(b, 24) == 4);
    const char* tags[] = {"CONF", "GLYP", "MASK", "PARM"};
    for (int s = 0; s < 4; ++s) {
        CHECK(std::memcmp(b.data() + kTable + kEntry * s, tags[s], 4) == 0);
        CHECK(section_offset(b, s) % 256 == 0);
    }
    CHECK(section_length(b, kGlyp) == 3 * 72);
    CHECK(section_length(b, kMask) == a.masks.size());
    CHECK(section_length(b, kParm) == a.params.size() * 4);
    CHECK(section_offset(b, kParm) + section_length(b, kParm) == b.size());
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
}

TEST_CASE("nocpack: version 1 files still read", "[nocpack]") {
    // Version 1 is version 2 without the training block at the end of CONF: drop the block's
    // "absent" flag from a version-2 file of a pack without training, and call it version 1.
    fs::path d = temp_dir("version1");
    NocPack a = sample_pack();
    a.has_training = false;
    write_nocpack((d / "v2.nocpack").string(), a);
    Bytes b = read_bytes(d / "v2.nocpack");
    std::size_t conf_end = section_offset(b, kConf) + section_length(b, kConf);
    REQUIRE(get_u32(b, conf_end - 4) == 0);
    REQUIRE(section_offset(b, kGlyp) >= conf_end); // the next payload stays where it is
    put_u32(b, 8, 1);
    put_u64(b, kTable + kConf * kEntry + 16, section_length(b, kConf) - 4);
    fix_crcs(b);
    write_bytes(d / "v1.nocpack", b);
    NocPack r = read_nocpack((d / "v1.nocpack").string());
    CHECK_FALSE(r.has_training);
    check_equal(a, r);
    // A version-1 file with the version-2 flag left in is rejected, not misread.
    put_u64(b, kTable + kConf * kEntry + 16, section_length(b, kConf) + 4);
    fix_crcs(b);
    write_bytes(d / "v1-extra.nocpack", b);
    check_rejected(d / "v1-extra.nocpack", "unexpected bytes");
}

TEST_CASE("nocpack: truncated or extended files are rejected", "[nocpack]") {
    fs::path d = temp_dir("truncated");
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
    fs::path d = temp_dir("flipped");
    Bytes good = good_bytes(d);
    const char* tags[] = {"CONF", "GLYP", "MASK", "PARM"};
    for (int s = 0; s < 4; ++s) {
        for (std::size_t at :
             {std::size_t{0}, section_length(good, s) / 2, section_length(good, s) - 1}) {
            INFO("section " << tags[s] << " byte " << at);
            check_patched(
                d, good, std::string("section ") + tags[s] + ": checksum mismatch",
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
    for (std::size_t at = kTable; at < kTable + 4 * kEntry; ++at) {
        INFO("table byte " << at);
        check_patched(
            d, good, "", [&](Bytes& b) { b[at] ^= 0x04; }, false);
    }
    // A padding byte between sections.
    check_patched(d, good, "padding", [&](Bytes& b) { b[section_offset(good, kGlyp) - 1] = 1; });
}

TEST_CASE("nocpack: wrong magic and other versions are rejected", "[nocpack]") {
    fs::path d = temp_dir("version");
    Bytes good = good_bytes(d);
    check_patched(d, good, "magic", [](Bytes& b) { b[0] = 'X'; });
    check_patched(d, good, "magic", [](Bytes& b) { b[7] = '!'; });
    check_patched(d, good, "format version 3, this noc reads versions 1 to 2",
                  [](Bytes& b) { put_u32(b, 8, 3); });
    check_patched(d, good, "format version 0", [](Bytes& b) { put_u32(b, 8, 0); });
    check_patched(d, good, "header size", [](Bytes& b) { put_u32(b, 12, 65); });
    check_patched(d, good, "reserved", [](Bytes& b) { b[50] = 1; });
}

TEST_CASE("nocpack: hostile files are rejected without crashing", "[nocpack]") {
    fs::path d = temp_dir("hostile");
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
        check_patched(d, good, "truncated",
                      [](Bytes& b) { put_u64(b, 16, 0xFFFFFFFFFFFFFFFFull); });
        check_patched(d, good, "trailing bytes", [](Bytes& b) { put_u64(b, 16, 65); });
    }
    SECTION("section table") {
        for (int s = 0; s < 4; ++s) {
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
        check_patched(d, good, "codepoint", [=](Bytes& b) { put_u32(b, glyp, 0xFFFFFFFFu); });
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
        check_patched(d, good, "not finite",
                      [=](Bytes& b) { put_u32(b, b.size() - 4, 0xFF800000u); });
        // One float short, the file and table consistent with it.
        check_patched(d, good, "section PARM", [=](Bytes& b) {
            b.resize(b.size() - 4);
            put_u64(b, 16, b.size());
            put_u64(b, kTable + kEntry * kParm + 16, section_length(b, kParm) - 4);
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

TEST_CASE("nocpack: write_nocpack rejects inconsistent packs", "[nocpack]") {
    fs::path d = temp_dir("invalid");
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
    };
    NocPack p = sample_pack();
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
    q.font_name.assign(5000, 'x');
    check_invalid(q, "font name");
    CHECK_FALSE(fs::exists(file));
}

TEST_CASE("nocpack: a failed write keeps the previous file and leaves no temporary", "[nocpack]") {
    fs::path d = temp_dir("atomic");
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
    fs::path d = temp_dir("missing");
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
    fs::path d = temp_dir("names");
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
    fs::path d = temp_dir("huge");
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

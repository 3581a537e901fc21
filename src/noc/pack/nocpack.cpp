// The .nocpack file, format version 4 (versions 1 to 3 still read; a pack whose parameters are
// stored as fp32 without compression is written as version 3, byte for byte as before). All
// integers and floats are little-endian whatever the host; floats and doubles are stored as their
// IEEE-754 bit patterns (u32 / u64).
//
//   Header, 64 bytes at offset 0:
//     0  char[8] magic "NOCPACK\0"
//     8  u32     format version (4, or 3 for fp32 uncompressed parameters; 1 and 2 are read too)
//    12  u32     header size (64)
//    16  u64     total file size in bytes
//    24  u32     section count (5; 4 in versions 1 and 2, which have no FONT)
//    28  u32     CRC-32 of the 64 header bytes with this field zeroed
//    32  u8[32]  reserved, zero
//   Section table, 5 (or 4) x 32 bytes at offset 64:
//     0  char[4] tag      8  u64 offset from the file start    24  u32 CRC-32 of the payload
//     4  u32 flags      16  u64 payload length in bytes       28  u32 reserved (0)
//   Flags are 0, except PARM's from version 4 on: bit 0 (1) the values are fp16, bit 1 (2) the
//   payload is a zlib stream of them.
//   Payloads, in table order, each at the next 256-byte boundary after the previous one (the
//   first at 256), zero padding between them; the file ends where the last one ends:
//     CONF  i32 levels, features, base_resolution; f64 per_level_scale; i32 log2_table_size,
//           hidden, hidden_layers; u32 texture_size S; f64 margin, spread, units_per_em;
//           u32 glyph count N; string font_name, font_family; u32 notes count (<= 256) and
//           that many (key, value) string pairs. A string is u32 length (<= 4096) + bytes.
//           Version 2 adds the training settings: u32 present (0 or 1), and when 1: i32
//           iterations, batch; f64 lr, lr_decay; i32 decay_every; f64 adam beta1, beta2, eps,
//           smooth_l1_beta; u64 seed; f64 frac_centres, frac_near; i32 near samples, band
//           samples; f64 near_offset.
//     GLYP  N x 72 bytes: u32 codepoint, glyph_index; f64 fit_scale, fit_offset_x,
//           fit_offset_y, advance, bearing_x, bearing_y, width, height. The codepoint is
//           0xFFFFFFFF (kNoCodepoint) for a glyph baked by index alone (version 3 on).
//     MASK  N x S x S bytes, one MaskState (0, 1, 2) per texel, top row first.
//     PARM  f32 x CacheBufferLayout(config, N).total_floats(): all models' parameters in the
//           cache buffer layout. The 256-byte alignment lets a loader read the payload straight
//           into a device-upload buffer. With flag 1 each value is an IEEE binary16 (u16)
//           instead; with flag 2 the payload is the zlib stream (RFC 1950) of those values,
//           which must inflate to exactly their byte count, at most 64 times its length plus
//           64 KiB (kMaxInflateRatio).
//     FONT  (version 3 on) the font's identity and, optionally, the font file: u32 identity
//           present (0 or 1); when 1: string style, postscript_name; u32 face_index (<= 65535);
//           f64 ascender, descender, line_gap, line_height, underline_position,
//           underline_thickness (font units); u64 font file size (1..256 MiB); u8[32] SHA-256 of
//           the font file; u32 embedded (0 or 1), and when 1 the font file's bytes (the size
//           above). Family and units per em stay in CONF.
//
// A reader validates every field before it trusts it: sizes are bounded before anything sized
// by the file is allocated, and every payload byte is covered by its section's CRC.
#include "noc/pack/nocpack.hpp"

#include "noc/font/font_file.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pack/half_float.hpp"
#include "noc/pack/section_sink.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/text_checks.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <new>
#include <unistd.h>

namespace noc {

namespace {

constexpr char kMagic[8] = {'N', 'O', 'C', 'P', 'A', 'C', 'K', '\0'};
constexpr std::uint32_t kVersion = 4;                 // written (3 when PARM has no flags)
constexpr std::uint32_t kPlainVersion = 3;            // written for fp32 uncompressed parameters
constexpr std::uint32_t kParmFp16 = 1, kParmZlib = 2; // PARM flags, version 4 on
// A zlib stream of parameters may inflate to at most this many times its length, plus
// kInflateSlack bytes, or it is refused before anything is inflated or allocated (zlib itself
// reaches about 1032:1 on zeros). Trained and freshly initialised parameters are noise in
// their low bits: a 50-iteration bake of 4 Arimo glyphs (noc bake --compress) stores its
// 249,856 bytes of fp32 parameters in a 230,802-byte stream (1.08:1; fp16 1.09:1). The writer
// refuses what the reader would.
constexpr std::uint64_t kMaxInflateRatio = 64;
constexpr std::uint64_t kInflateSlack = 65536; // a few models of zeros, however small the stream
constexpr std::uint32_t kOldestVersion = 1;    // still read
constexpr std::uint32_t kHeaderSize = 64;
constexpr std::uint32_t kSectionCount = 5; // written; versions 1 and 2 have the first 4
constexpr std::uint32_t kEntrySize = 32;
constexpr std::uint64_t kAlign = 256;
constexpr std::uint64_t kGlyphRecord = 72;
constexpr std::uint32_t kMaxGlyphs = 1000000;
constexpr std::uint32_t kMaxTexture = 4096;
constexpr std::uint32_t kMaxString = 4096;
constexpr std::uint32_t kMaxSettings = kMaxPackNotes;
constexpr std::uint32_t kMaxFaceIndex = 65535;
const char* const kTags[kSectionCount] = {"CONF", "GLYP", "MASK", "PARM", "FONT"};
enum Section { kConf, kGlyp, kMask, kParm, kFont };

std::uint32_t section_count(std::uint32_t version) {
    return version >= 3 ? 5 : 4;
}

std::uint64_t align_up(std::uint64_t n) {
    return (n + kAlign - 1) / kAlign * kAlign;
}

std::uint32_t crc(const std::uint8_t* data, std::size_t size) {
    return crc32_continue(0, data, size);
}

// Throws one kind of error, every message prefixed with the file path.
struct Fail {
    ErrorKind kind;
    std::string prefix;
    [[noreturn]] void operator()(const std::string& what) const {
        throw Error(kind, prefix + ": " + what);
    }
};

// --- checks shared by the writer (InvalidArgument) and the reader (PackFormat) --------------

void check_config(const Fail& fail, const ModelConfig& c) {
    // ModelConfig::resolution() casts base * scale^(levels-1) to int; bound it first so a
    // hostile config cannot overflow that conversion inside validate().
    if (c.levels >= 1 && c.levels <= 16 && c.base_resolution >= 1 && c.per_level_scale >= 1.0 &&
        c.per_level_scale <= 4.0 &&
        c.base_resolution * std::pow(c.per_level_scale, c.levels - 1) > 1e9)
        fail("model configuration: finest level resolution exceeds 65535");
    try {
        c.validate();
    } catch (const Error& e) {
        fail(e.what());
    }
}

void check_scalars(const Fail& fail, std::uint32_t texture_size, double margin, double spread,
                   double units_per_em, std::uint64_t glyphs) {
    if (texture_size < 1 || texture_size > kMaxTexture)
        fail("texture size " + std::to_string(texture_size) + " is not in 1.." +
             std::to_string(kMaxTexture));
    if (!(std::isfinite(margin) && margin >= 0)) fail("margin must be finite and >= 0");
    if (!(std::isfinite(spread) && spread > 0)) fail("spread must be finite and > 0");
    if (!(std::isfinite(units_per_em) && units_per_em > 0))
        fail("units per em must be finite and > 0");
    if (glyphs > kMaxGlyphs)
        fail("glyph count " + std::to_string(glyphs) + " exceeds " + std::to_string(kMaxGlyphs));
}

void check_string(const Fail& fail, const char* what, std::uint64_t size) {
    if (size > kMaxString)
        fail(std::string(what) + " is " + std::to_string(size) + " bytes, at most " +
             std::to_string(kMaxString) + " allowed");
}

// Strings of a pack are printed and the font name is looked up as a file beside the pack:
// plain text only, and the name one path component (or empty).
void check_text(const Fail& fail, const char* what, const std::string& v) {
    check_string(fail, what, v.size());
    if (!is_plain_text(v))
        fail(std::string(what) + " '" + printable(v) +
             "' holds control characters or invalid UTF-8");
}

void check_font_name(const Fail& fail, const std::string& v) {
    check_text(fail, "font name", v);
    if (!v.empty() && !is_single_path_component(v))
        fail("font name '" + printable(v) + "' is not a plain file name");
}

void check_glyph(const Fail& fail, std::size_t i, const PackGlyph& g, std::uint32_t version) {
    std::string where = "glyph " + std::to_string(i) + ": ";
    if (g.codepoint > 0x10FFFF && !(g.codepoint == kNoCodepoint && version >= 3))
        fail(where + "codepoint " + std::to_string(g.codepoint) + " is past U+10FFFF");
    const double values[] = {g.fit_scale, g.fit_offset_x, g.fit_offset_y, g.advance,
                             g.bearing_x, g.bearing_y,    g.width,        g.height};
    for (double v : values)
        if (!std::isfinite(v)) fail(where + "non-finite fit or metric");
    // Bounded far beyond any real font (2^16 units per em, a 4096-texel grid), so arithmetic on
    // them stays finite and converts to integers safely downstream.
    if (!(g.fit_scale >= 1e-9 && g.fit_scale <= 1e9)) fail(where + "fit scale out of range");
    for (double v : values)
        if (std::fabs(v) > 1e9) fail(where + "fit or metric beyond 1e9");
}

void check_font_identity(const Fail& fail, const NocPack& p) {
    if (!p.has_font_identity) {
        if (!p.font_file.empty()) fail("font file embedded without the font's identity");
        return;
    }
    const PackFontIdentity& f = p.font;
    check_text(fail, "font style", f.style);
    check_text(fail, "PostScript name", f.postscript_name);
    if (f.face_index > kMaxFaceIndex)
        fail("face index " + std::to_string(f.face_index) + " exceeds " +
             std::to_string(kMaxFaceIndex));
    for (double v : {f.ascender, f.descender, f.line_gap, f.line_height, f.underline_position,
                     f.underline_thickness})
        if (!(std::isfinite(v) && std::fabs(v) <= 1e9))
            fail("font line metric not finite or beyond 1e9");
    if (f.file_size < 1 || f.file_size > kMaxFontFileBytes)
        fail("font file size " + std::to_string(f.file_size) + " is not in 1.." +
             std::to_string(kMaxFontFileBytes));
    if (!p.font_file.empty() && p.font_file.size() != f.file_size)
        fail("embedded font file of " + std::to_string(p.font_file.size()) +
             " bytes, the identity says " + std::to_string(f.file_size));
}

void check_training(const Fail& fail, const TrainSettings& t) {
    try {
        t.validate();
    } catch (const Error& e) {
        fail(e.what());
    }
}

void check_masks(const Fail& fail, const std::uint8_t* m, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        if (m[i] > 2)
            fail("mask byte " + std::to_string(i) + " is " + std::to_string(m[i]) +
                 ", mask states are 0..2");
}

// --- little-endian encoding -----------------------------------------------------------------

std::uint32_t f32_bits(float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    return u;
}
std::uint64_t f64_bits(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    return u;
}

void store_u32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
        p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void store_u64(std::uint8_t* p, std::uint64_t v) {
    for (int i = 0; i < 8; ++i)
        p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t load_u32(const std::uint8_t* p) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
    return v;
}
std::uint64_t load_u64(const std::uint8_t* p) {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
        v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
    return v;
}

struct Writer {
    std::vector<std::uint8_t>& out;
    void u32(std::uint32_t v) {
        std::size_t at = out.size();
        out.resize(at + 4);
        store_u32(out.data() + at, v);
    }
    void u64(std::uint64_t v) {
        std::size_t at = out.size();
        out.resize(at + 8);
        store_u64(out.data() + at, v);
    }
    void i32(int v) { u32(static_cast<std::uint32_t>(v)); }
    void f64(double v) { u64(f64_bits(v)); }
    void str(const std::string& s) {
        u32(static_cast<std::uint32_t>(s.size()));
        out.insert(out.end(), s.begin(), s.end());
    }
};

// Bounds-checked cursor over one section's payload.
struct Reader {
    const Fail& fail;
    const std::uint8_t* p;
    std::size_t size;
    std::size_t at = 0;

    const std::uint8_t* take(std::size_t n) {
        if (n > size - at) fail("truncated at byte " + std::to_string(at));
        const std::uint8_t* q = p + at;
        at += n;
        return q;
    }
    std::uint32_t u32() { return load_u32(take(4)); }
    std::uint64_t u64() { return load_u64(take(8)); }
    int i32() { return static_cast<int>(u32()); }
    double f64() {
        std::uint64_t u = load_u64(take(8));
        double v;
        std::memcpy(&v, &u, 8);
        return v;
    }
    std::string str(const char* what) {
        std::uint32_t n = u32();
        check_string(fail, what, n); // bound before allocating
        const std::uint8_t* q = take(n);
        return std::string(reinterpret_cast<const char*>(q), n);
    }
};

std::string hex(std::uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
    return buf;
}

// The 64-byte header of a file of `size` bytes: magic, version, sizes and checksum. Checked
// before anything else, so a file that is no pack is refused after reading 64 bytes.
void check_header(const Fail& fail, const std::uint8_t* h, std::uint64_t size) {
    // (The section count a version has is checked last, after the file size.)
    if (std::memcmp(h, kMagic, 8) != 0) fail("not a .nocpack file (bad magic)");
    std::uint32_t version = load_u32(h + 8);
    if (version < kOldestVersion || version > kVersion)
        fail("format version " + std::to_string(version) + ", this noc reads versions " +
             std::to_string(kOldestVersion) + " to " + std::to_string(kVersion));
    if (load_u32(h + 12) != kHeaderSize)
        fail("header size " + std::to_string(load_u32(h + 12)) + ", expected " +
             std::to_string(kHeaderSize));
    {
        std::uint8_t copy[kHeaderSize];
        std::memcpy(copy, h, kHeaderSize);
        store_u32(copy + 28, 0);
        if (crc(copy, kHeaderSize) != load_u32(h + 28)) fail("header checksum mismatch");
    }
    for (std::uint32_t i = 32; i < kHeaderSize; ++i)
        if (h[i] != 0) fail("reserved header bytes are not zero");
    std::uint64_t total = load_u64(h + 16);
    if (total != size)
        fail((total > size ? "truncated: header says " : "trailing bytes: header says ") +
             std::to_string(total) + " bytes, file has " + std::to_string(size));
    std::uint32_t sections = load_u32(h + 24);
    if (sections != section_count(version))
        fail(std::to_string(sections) + " sections, version " + std::to_string(version) + " has " +
             std::to_string(section_count(version)));
}

// What the writer checks of a pack's fields before it writes the first `count` glyphs (with
// `notes`, in format `version`): everything but the parameters.
void check_fields(const Fail& fail, const NocPack& pack, std::uint32_t count,
                  const std::vector<std::pair<std::string, std::string>>& notes,
                  std::uint32_t version) {
    const std::size_t all = pack.glyphs.size();
    check_config(fail, pack.config);
    check_scalars(fail, pack.texture_size, pack.margin, pack.spread, pack.units_per_em, count);
    check_font_name(fail, pack.font_name);
    check_text(fail, "font family", pack.font_family);
    if (notes.size() > kMaxSettings)
        fail(std::to_string(notes.size()) + " notes, at most " + std::to_string(kMaxSettings) +
             " allowed");
    for (const auto& kv : notes) {
        check_text(fail, "note key", kv.first);
        check_text(fail, "note value", kv.second);
    }
    if (pack.has_training) check_training(fail, pack.training);
    check_font_identity(fail, pack);
    for (std::size_t i = 0; i < count; ++i)
        check_glyph(fail, i, pack.glyphs[i], version);
    const std::uint64_t texels = std::uint64_t{pack.texture_size} * pack.texture_size;
    // A pack's own masks are N x S x S; a checkpoint's may end after the glyphs trained so far.
    if (pack.masks.size() % texels != 0 || pack.masks.size() < count * texels ||
        pack.masks.size() > all * texels || (count == all && pack.masks.size() != all * texels))
        fail("masks hold " + std::to_string(pack.masks.size()) + " bytes, " +
             std::to_string(count) + " glyphs x " + std::to_string(texels) + " texels expected");
    check_masks(fail, pack.masks.data(), count * texels);
}

} // namespace

void check_nocpack(const NocPack& pack, const std::string& label) {
    const Fail fail{ErrorKind::InvalidArgument, label};
    const bool plain = pack.storage == ParamStorage{};
    check_fields(fail, pack, static_cast<std::uint32_t>(pack.glyphs.size()), pack.notes,
                 plain ? kPlainVersion : kVersion);
    const CacheBufferLayout layout(pack.config, static_cast<std::uint32_t>(pack.glyphs.size()));
    if (pack.params.size() != layout.total_floats())
        fail("params hold " + std::to_string(pack.params.size()) +
             " floats, the cache buffer layout of " + std::to_string(pack.glyphs.size()) +
             " models needs " + std::to_string(layout.total_floats()));
    for (std::size_t i = 0; i < pack.params.size(); ++i) {
        if (!std::isfinite(pack.params[i])) fail("param " + std::to_string(i) + " is not finite");
        if (pack.storage.precision == ParamPrecision::Fp16 && std::fabs(pack.params[i]) > kHalfMax)
            fail("param " + std::to_string(i) + " is beyond fp16's range: store it as fp32");
    }
}

void write_nocpack(const std::string& path, const NocPack& pack) {
    PendingOutput out(path);
    write_nocpack(out, pack);
}

namespace {

// Inflates a zlib stream that must hold exactly `expected` bytes, handing them to `put` a chunk
// at a time (each chunk a multiple of 4 bytes but the last): the inflated bytes are never
// held whole.
void inflate_chunks(const Fail& fail, const std::uint8_t* in, std::size_t size,
                    std::uint64_t expected,
                    const std::function<void(const std::uint8_t*, std::size_t)>& put) {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) fail("zlib cannot start inflating");
    struct End {
        z_stream* z;
        ~End() { inflateEnd(z); }
    } end_stream{&z};
    std::size_t left = size; // input not yet given to zlib (its lengths are 32-bit)
    auto refill = [&] {
        if (z.avail_in != 0 || left == 0) return;
        const std::size_t n = std::min<std::size_t>(left, std::size_t{1} << 30);
        z.next_in = const_cast<Bytef*>(in + (size - left));
        z.avail_in = static_cast<uInt>(n);
        left -= n;
    };
    auto corrupt = [&](int rc) {
        fail(std::string("the zlib stream is corrupt (") +
             (rc == Z_DATA_ERROR  ? "bad data"
              : rc == Z_BUF_ERROR ? "truncated"
                                  : "zlib error") +
             ")");
    };
    // Inflates into out[0, n) until it is full or the stream ends; true at the stream's end.
    auto inflate_into = [&](std::uint8_t* out, std::size_t n) {
        z.next_out = out;
        z.avail_out = static_cast<uInt>(n);
        while (z.avail_out > 0) {
            refill();
            const int rc = inflate(&z, Z_NO_FLUSH);
            if (rc == Z_STREAM_END) return true;
            if (rc != Z_OK) corrupt(rc); // Z_BUF_ERROR: no input left before the stream's end
        }
        return false;
    };
    constexpr std::size_t kChunk = std::size_t{1} << 16;
    std::vector<std::uint8_t> chunk(
        static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, expected)));
    std::uint64_t done = 0;
    bool ended = false;
    while (done < expected && !ended) {
        const std::size_t want =
            static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, expected - done));
        ended = inflate_into(chunk.data(), want);
        const std::size_t got = want - z.avail_out;
        done += got;
        if (ended && done < expected) break;
        put(chunk.data(), got);
    }
    if (!ended) {
        // All `expected` bytes are out: the stream must end here, with no byte more.
        std::uint8_t extra;
        ended = inflate_into(&extra, 1);
        if (z.avail_out == 0)
            fail("the zlib stream holds more than the " + std::to_string(expected) +
                 " bytes of the parameters");
    }
    const std::uint64_t used = size - left - z.avail_in;
    if (done != expected || used != size)
        fail("the zlib stream inflates to " + std::to_string(done) + " bytes from " +
             std::to_string(used) + " of its " + std::to_string(size) + ", " +
             std::to_string(expected) + " expected");
}

// What this machine can hold: its physical memory (no bound when unknown).
std::uint64_t memory_budget() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page <= 0) return std::numeric_limits<std::uint64_t>::max();
    return std::uint64_t(pages) * std::uint64_t(page);
}

} // namespace

void write_nocpack(PendingOutput& out, const NocPack& pack) {
    write_nocpack_prefix(out, pack, static_cast<std::uint32_t>(pack.glyphs.size()), {});
}

void write_nocpack_prefix(PendingOutput& out, const NocPack& pack, std::uint32_t count,
                          const std::vector<std::pair<std::string, std::string>>& extra_notes) {
    write_nocpack_prefix(out, pack, count, extra_notes, ParamReader{});
}

void write_nocpack_prefix(PendingOutput& out, const NocPack& pack, std::uint32_t count,
                          const std::vector<std::pair<std::string, std::string>>& extra_notes,
                          const ParamReader& reader) {
    const std::string& path = out.path();
    Fail fail{ErrorKind::InvalidArgument, path};
    const std::uint32_t parm_flags =
        (pack.storage.precision == ParamPrecision::Fp16 ? kParmFp16 : 0) |
        (pack.storage.compressed ? kParmZlib : 0);
    const std::uint32_t version = parm_flags != 0 ? kVersion : kPlainVersion;
    const std::size_t all = pack.glyphs.size();
    if (count > all)
        fail("the first " + std::to_string(count) + " glyphs of a pack of " + std::to_string(all));
    std::vector<std::pair<std::string, std::string>> notes = pack.notes;
    notes.insert(notes.end(), extra_notes.begin(), extra_notes.end());
    // Refuse anything read_nocpack would reject, so every written file can be read back.
    check_fields(fail, pack, count, notes, version);
    const std::uint64_t texels = std::uint64_t{pack.texture_size} * pack.texture_size;
    const CacheBufferLayout layout(pack.config, static_cast<std::uint32_t>(all));
    if (reader && !pack.params.empty()) fail("params both in the pack and from a reader");
    if (!reader && pack.params.size() != layout.total_floats())
        fail("params hold " + std::to_string(pack.params.size()) +
             " floats, the cache buffer "
             "layout of " +
             std::to_string(all) + " models needs " + std::to_string(layout.total_floats()));
    // Parameter i of the section (counted as stored): finite, and within fp16's range when so
    // stored.
    auto check_params = [&](const float* p, std::size_t n, std::uint64_t index) {
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(p[i])) fail("param " + std::to_string(index + i) + " is not finite");
            if (pack.storage.precision == ParamPrecision::Fp16 && std::fabs(p[i]) > kHalfMax)
                fail("param " + std::to_string(index + i) + " (" + std::to_string(p[i]) +
                     ") is beyond fp16's range (" + std::to_string(kHalfMax) +
                     "): store it as fp32");
        }
    };
    // The first `count` models of each component are that component in the layout of `count`
    // models: the parameter section is these runs, back to back, handed to f a piece at a time
    // (from memory, or read a few models at a time from the reader, and checked as read), with
    // the index of its first parameter.
    std::vector<float> piece;
    using RunSink = std::function<void(const float*, std::size_t, std::uint64_t)>;
    auto each_run = [&](const RunSink& f) {
        std::uint64_t index = 0;
        for (std::size_t c = 0; c < layout.components().size(); ++c) {
            const CblComponent& comp = layout.components()[c];
            if (!reader) {
                const std::size_t n = std::size_t(comp.stride) * count;
                f(pack.params.data() + comp.offset, n, index);
                index += n;
                continue;
            }
            const std::uint32_t per = std::max<std::uint32_t>(1, (1u << 18) / comp.stride);
            for (std::uint32_t m = 0; m < count; m += per) {
                const std::uint32_t k = std::min(per, count - m);
                piece.resize(std::size_t(comp.stride) * k);
                reader(c, m, k, piece.data());
                check_params(piece.data(), piece.size(), index);
                f(piece.data(), piece.size(), index);
                index += piece.size();
            }
        }
    };
    // Parameters in memory are refused before anything is written.
    if (!reader) each_run(check_params);

    // The small payloads in memory; masks, parameters and the font file streamed from the pack.
    std::vector<std::uint8_t> conf, glyp, font;
    {
        Writer w{conf};
        const ModelConfig& c = pack.config;
        w.i32(c.levels);
        w.i32(c.features);
        w.i32(c.base_resolution);
        w.f64(c.per_level_scale);
        w.i32(c.log2_table_size);
        w.i32(c.hidden);
        w.i32(c.hidden_layers);
        w.u32(pack.texture_size);
        w.f64(pack.margin);
        w.f64(pack.spread);
        w.f64(pack.units_per_em);
        w.u32(count);
        w.str(pack.font_name);
        w.str(pack.font_family);
        w.u32(static_cast<std::uint32_t>(notes.size()));
        for (const auto& kv : notes) {
            w.str(kv.first);
            w.str(kv.second);
        }
        w.u32(pack.has_training ? 1 : 0);
        if (pack.has_training) {
            const TrainSettings& t = pack.training;
            w.i32(t.iterations);
            w.i32(t.batch);
            w.f64(t.lr);
            w.f64(t.lr_decay);
            w.i32(t.decay_every);
            w.f64(t.adam.beta1);
            w.f64(t.adam.beta2);
            w.f64(t.adam.eps);
            w.f64(t.huber_beta);
            w.u64(t.seed);
            w.f64(t.frac_centres);
            w.f64(t.frac_near);
            w.i32(t.samples.near);
            w.i32(t.samples.band);
            w.f64(t.samples.near_offset);
        }
    }
    {
        Writer w{glyp};
        glyp.reserve(std::size_t(count) * kGlyphRecord);
        for (std::size_t i = 0; i < count; ++i) {
            const PackGlyph& g = pack.glyphs[i];
            w.u32(g.codepoint);
            w.u32(g.glyph_index);
            for (double v : {g.fit_scale, g.fit_offset_x, g.fit_offset_y, g.advance, g.bearing_x,
                             g.bearing_y, g.width, g.height})
                w.f64(v);
        }
    }
    {
        Writer w{font};
        w.u32(pack.has_font_identity ? 1 : 0);
        if (pack.has_font_identity) {
            const PackFontIdentity& f = pack.font;
            w.str(f.style);
            w.str(f.postscript_name);
            w.u32(f.face_index);
            for (double v : {f.ascender, f.descender, f.line_gap, f.line_height,
                             f.underline_position, f.underline_thickness})
                w.f64(v);
            w.u64(f.file_size);
            font.insert(font.end(), f.sha256.begin(), f.sha256.end());
            w.u32(pack.font_file.empty() ? 0 : 1);
        }
    }

    out.commit_with([&](const std::string& tmp) {
        SectionSink sink(tmp, path);
        SectionSink::Section sections[kSectionCount];
        auto next = [&] { return align_up(sink.position()); };
        sink.begin(kHeaderSize + kSectionCount * kEntrySize, false); // the table's place, zeros
        sink.end();
        sink.begin(next(), false);
        sink.put(conf.data(), conf.size());
        sections[kConf] = sink.end();
        sink.begin(next(), false);
        sink.put(glyp.data(), glyp.size());
        sections[kGlyp] = sink.end();
        sink.begin(next(), false);
        sink.put(pack.masks.data(), count * texels);
        sections[kMask] = sink.end();
        sink.begin(next(), pack.storage.compressed);
        std::vector<std::uint8_t> chunk;
        each_run([&](const float* p, std::size_t n, std::uint64_t) {
            constexpr std::size_t kChunk = 1 << 14; // floats converted at a time
            for (std::size_t i = 0; i < n; i += kChunk) {
                const std::size_t m = std::min(kChunk, n - i);
                if (pack.storage.precision == ParamPrecision::Fp16) {
                    chunk.resize(2 * m);
                    for (std::size_t j = 0; j < m; ++j) {
                        const std::uint16_t h = float_to_half(p[i + j]);
                        chunk[2 * j] = static_cast<std::uint8_t>(h & 0xFF);
                        chunk[2 * j + 1] = static_cast<std::uint8_t>(h >> 8);
                    }
                } else {
                    chunk.resize(4 * m);
                    for (std::size_t j = 0; j < m; ++j)
                        store_u32(chunk.data() + 4 * j, f32_bits(p[i + j]));
                }
                sink.put(chunk.data(), chunk.size());
            }
        });
        sections[kParm] = sink.end();
        if (pack.storage.compressed) {
            // The reader's bound on a stream's inflation (kMaxInflateRatio): parameters of
            // that much structure (zeros) are refused rather than written unreadable.
            const std::uint64_t bytes = CacheBufferLayout(pack.config, count).total_floats() *
                                        (pack.storage.precision == ParamPrecision::Fp16 ? 2 : 4);
            if (bytes > kMaxInflateRatio * sections[kParm].length + kInflateSlack)
                fail("the parameters' " + std::to_string(bytes) + " bytes compress to " +
                     std::to_string(sections[kParm].length) + ", more than the " +
                     std::to_string(kMaxInflateRatio) +
                     "-fold a reader accepts: store them uncompressed");
        }
        sink.begin(next(), false);
        sink.put(font.data(), font.size());
        if (pack.has_font_identity && !pack.font_file.empty())
            sink.put(pack.font_file.data(), pack.font_file.size());
        sections[kFont] = sink.end();

        std::uint8_t head[kHeaderSize + kSectionCount * kEntrySize] = {};
        std::memcpy(head, kMagic, 8);
        store_u32(head + 8, version);
        store_u32(head + 12, kHeaderSize);
        store_u64(head + 16, sink.position());
        store_u32(head + 24, kSectionCount);
        store_u32(head + 28, crc(head, kHeaderSize));
        for (std::uint32_t s = 0; s < kSectionCount; ++s) {
            std::uint8_t* e = head + kHeaderSize + s * kEntrySize;
            std::memcpy(e, kTags[s], 4);
            if (s == kParm) store_u32(e + 4, parm_flags);
            store_u64(e + 8, sections[s].offset);
            store_u64(e + 16, sections[s].length);
            store_u32(e + 24, sections[s].crc);
        }
        sink.finish_at(0, head, sizeof head);
    });
}

NocPack parse_nocpack(const std::uint8_t* bytes_in, std::size_t bytes, const std::string& path) {
    Fail fail{ErrorKind::PackFormat, path};
    const std::uint64_t size = bytes;
    if (size < kHeaderSize)
        fail("truncated: " + std::to_string(size) + " bytes, shorter than the " +
             std::to_string(kHeaderSize) + "-byte header");
    struct View {
        const std::uint8_t* p;
        std::size_t n;
        const std::uint8_t* data() const { return p; }
        std::size_t size() const { return n; }
        std::uint8_t operator[](std::size_t i) const { return p[i]; }
    } file{bytes_in, bytes};
    // Header.
    const std::uint8_t* h = file.data();
    check_header(fail, h, size);
    const std::uint32_t version = load_u32(h + 8);
    const std::uint32_t sections = section_count(version);
    const std::uint64_t table_end = kHeaderSize + sections * kEntrySize;
    if (size < table_end) fail("truncated: file ends inside the section table");

    // Section table: tags in order, each payload in bounds, at its aligned place after the
    // previous one, zero padding between them, and the file ending where the last one ends.
    const std::uint8_t* data[kSectionCount] = {};
    std::uint64_t length[kSectionCount] = {};
    std::uint32_t parm_flags = 0;
    std::uint64_t end = table_end;
    for (std::uint32_t s = 0; s < sections; ++s) {
        const std::uint8_t* e = h + kHeaderSize + s * kEntrySize;
        std::string name = std::string("section ") + kTags[s];
        if (std::memcmp(e, kTags[s], 4) != 0)
            fail("section " + std::to_string(s) + " is not " + kTags[s]);
        const std::uint32_t flags = load_u32(e + 4);
        const std::uint32_t allowed = s == kParm && version >= 4 ? kParmFp16 | kParmZlib : 0;
        if ((flags & ~allowed) != 0 || load_u32(e + 28) != 0)
            fail(name + ": flags " + hex(flags) + " or reserved field not allowed in version " +
                 std::to_string(version));
        if (s == kParm) parm_flags = flags;
        std::uint64_t off = load_u64(e + 8);
        std::uint64_t len = load_u64(e + 16);
        if (off > size || len > size - off) // overflow-safe off + len > size
            fail(name + ": offset " + hex(off) + " + length " + hex(len) +
                 " runs past the end of the file (" + std::to_string(size) + " bytes)");
        if (off < end) fail(name + ": overlaps the previous section or the header");
        if (off % kAlign != 0 || off != align_up(end))
            fail(name + ": offset " + std::to_string(off) + " is not at the aligned position " +
                 std::to_string(align_up(end)));
        for (std::uint64_t i = end; i < off; ++i)
            if (file[i] != 0) fail(name + ": padding before the payload is not zero");
        data[s] = h + off;
        length[s] = len;
        end = off + len;
        if (crc(data[s], static_cast<std::size_t>(len)) != load_u32(e + 24))
            fail(name + ": checksum mismatch");
    }
    if (end != size)
        fail("trailing bytes: sections end at " + std::to_string(end) + ", file has " +
             std::to_string(size));

    // CONF.
    NocPack pack;
    std::uint32_t count = 0;
    {
        Fail cf{ErrorKind::PackFormat, path + ": section CONF"};
        Reader r{cf, data[kConf], static_cast<std::size_t>(length[kConf])};
        ModelConfig& c = pack.config;
        c.levels = r.i32();
        c.features = r.i32();
        c.base_resolution = r.i32();
        c.per_level_scale = r.f64();
        c.log2_table_size = r.i32();
        c.hidden = r.i32();
        c.hidden_layers = r.i32();
        check_config(cf, c);
        pack.texture_size = r.u32();
        pack.margin = r.f64();
        pack.spread = r.f64();
        pack.units_per_em = r.f64();
        count = r.u32();
        check_scalars(cf, pack.texture_size, pack.margin, pack.spread, pack.units_per_em, count);
        pack.font_name = r.str("font name");
        check_font_name(cf, pack.font_name);
        pack.font_family = r.str("font family");
        check_text(cf, "font family", pack.font_family);
        std::uint32_t n = r.u32();
        if (n > kMaxSettings)
            cf(std::to_string(n) + " notes, at most " + std::to_string(kMaxSettings) + " allowed");
        pack.notes.reserve(n);
        for (std::uint32_t i = 0; i < n; ++i) {
            std::string key = r.str("note key");
            check_text(cf, "note key", key);
            std::string value = r.str("note value");
            check_text(cf, "note value", value);
            pack.notes.emplace_back(std::move(key), std::move(value));
        }
        if (version >= 2) {
            std::uint32_t present = r.u32();
            if (present > 1) cf("training flag " + std::to_string(present) + " is not 0 or 1");
            pack.has_training = present == 1;
            if (pack.has_training) {
                TrainSettings& t = pack.training;
                t.iterations = r.i32();
                t.batch = r.i32();
                t.lr = r.f64();
                t.lr_decay = r.f64();
                t.decay_every = r.i32();
                t.adam.beta1 = r.f64();
                t.adam.beta2 = r.f64();
                t.adam.eps = r.f64();
                t.huber_beta = r.f64();
                t.seed = r.u64();
                t.frac_centres = r.f64();
                t.frac_near = r.f64();
                t.samples.near = r.i32();
                t.samples.band = r.i32();
                t.samples.near_offset = r.f64();
                check_training(cf, t);
            }
        }
        if (r.at != r.size)
            cf(std::to_string(r.size - r.at) + " unexpected bytes after the training settings");
    }

    // GLYP.
    {
        Fail gf{ErrorKind::PackFormat, path + ": section GLYP"};
        if (length[kGlyp] != std::uint64_t{count} * kGlyphRecord)
            gf("length " + std::to_string(length[kGlyp]) + ", " + std::to_string(count) +
               " glyphs need " + std::to_string(std::uint64_t{count} * kGlyphRecord));
        Reader r{gf, data[kGlyp], static_cast<std::size_t>(length[kGlyp])};
        pack.glyphs.resize(count);
        for (std::uint32_t i = 0; i < count; ++i) {
            PackGlyph& g = pack.glyphs[i];
            g.codepoint = r.u32();
            g.glyph_index = r.u32();
            for (double* v : {&g.fit_scale, &g.fit_offset_x, &g.fit_offset_y, &g.advance,
                              &g.bearing_x, &g.bearing_y, &g.width, &g.height})
                *v = r.f64();
            check_glyph(gf, i, g, version);
        }
    }

    // MASK. count <= 1e6 and S <= 4096 keep the product far from overflowing 64 bits, and the
    // length was already bounded by the file size.
    {
        Fail mf{ErrorKind::PackFormat, path + ": section MASK"};
        std::uint64_t expected = std::uint64_t{count} * pack.texture_size * pack.texture_size;
        if (length[kMask] != expected)
            mf("length " + std::to_string(length[kMask]) + ", " + std::to_string(count) +
               " masks of " + std::to_string(pack.texture_size) + "x" +
               std::to_string(pack.texture_size) + " need " + std::to_string(expected));
        check_masks(mf, data[kMask], static_cast<std::size_t>(expected));
        pack.masks.assign(data[kMask], data[kMask] + expected);
    }

    // PARM. The config is valid and count bounded, so the layout is safe to compute.
    {
        Fail pf{ErrorKind::PackFormat, path + ": section PARM"};
        CacheBufferLayout layout(pack.config, count);
        const std::uint64_t floats = layout.total_floats();
        pack.storage.precision =
            (parm_flags & kParmFp16) != 0 ? ParamPrecision::Fp16 : ParamPrecision::Fp32;
        pack.storage.compressed = (parm_flags & kParmZlib) != 0;
        const std::uint64_t value_bytes = pack.storage.precision == ParamPrecision::Fp16 ? 2 : 4;
        const std::uint64_t stored = length[kParm];
        // floats is at most 1e6 models of at most kMaxModelParams each: no overflow below.
        const std::uint64_t value_total = floats * value_bytes;
        if (pack.storage.compressed) {
            // Bounded by the stream's length before anything is inflated (a zip bomb is
            // refused here), as an uncompressed payload is by the file's.
            if (value_total > kMaxInflateRatio * stored + kInflateSlack)
                pf("a zlib stream of " + std::to_string(stored) + " bytes claims the " +
                   std::to_string(value_total) + " bytes of " + std::to_string(floats) +
                   " parameters, more than " + std::to_string(kMaxInflateRatio) +
                   " times its length");
        } else if (stored != value_total) {
            pf("length " + std::to_string(stored) + ", the cache buffer layout of " +
               std::to_string(count) + " models needs " + std::to_string(floats) + " " +
               param_precision_name(pack.storage.precision) + " values (" +
               std::to_string(value_total) + " bytes)");
        }
        // The floats the parameters take in memory, against what the machine has, before
        // they are allocated.
        const std::uint64_t budget = memory_budget();
        if (floats > budget / sizeof(float))
            pf("the parameters of " + std::to_string(count) + " models take " +
               std::to_string(floats * sizeof(float)) +
               " bytes, more than this machine's memory (" + std::to_string(budget) + " bytes)");
        try {
            pack.params.resize(static_cast<std::size_t>(floats));
        } catch (const std::bad_alloc&) {
            throw Error(ErrorKind::Io, path + ": section PARM: out of memory allocating " +
                                           std::to_string(floats * sizeof(float)) + " bytes");
        }
        // Values converted as they come, straight into the parameters (inflated a chunk at a
        // time when compressed).
        std::size_t next = 0;
        auto convert = [&](const std::uint8_t* values, std::size_t length_in) {
            const std::size_t n = static_cast<std::size_t>(length_in / value_bytes);
            for (std::size_t k = 0; k < n; ++k, ++next) {
                float v;
                if (value_bytes == 2) {
                    v = half_to_float(
                        static_cast<std::uint16_t>(values[2 * k] | values[2 * k + 1] << 8));
                } else {
                    std::uint32_t u = load_u32(values + 4 * k);
                    std::memcpy(&v, &u, 4);
                }
                if (!std::isfinite(v)) pf("param " + std::to_string(next) + " is not finite");
                pack.params[next] = v;
            }
        };
        if (pack.storage.compressed)
            inflate_chunks(pf, data[kParm], static_cast<std::size_t>(stored), value_total, convert);
        else
            convert(data[kParm], static_cast<std::size_t>(stored));
    }
    // FONT.
    if (version >= 3) {
        Fail ff{ErrorKind::PackFormat, path + ": section FONT"};
        Reader r{ff, data[kFont], static_cast<std::size_t>(length[kFont])};
        std::uint32_t present = r.u32();
        if (present > 1) ff("identity flag " + std::to_string(present) + " is not 0 or 1");
        pack.has_font_identity = present == 1;
        if (pack.has_font_identity) {
            PackFontIdentity& f = pack.font;
            f.style = r.str("font style");
            f.postscript_name = r.str("PostScript name");
            f.face_index = r.u32();
            for (double* v : {&f.ascender, &f.descender, &f.line_gap, &f.line_height,
                              &f.underline_position, &f.underline_thickness})
                *v = r.f64();
            f.file_size = r.u64();
            const std::uint8_t* digest = r.take(f.sha256.size());
            std::copy(digest, digest + f.sha256.size(), f.sha256.begin());
            check_font_identity(ff, pack); // bounds file_size before it sizes anything
            std::uint32_t embedded = r.u32();
            if (embedded > 1) ff("embedded flag " + std::to_string(embedded) + " is not 0 or 1");
            if (embedded == 1) {
                const std::uint8_t* font_bytes = r.take(static_cast<std::size_t>(f.file_size));
                pack.font_file.assign(font_bytes, font_bytes + f.file_size);
            }
        }
        if (r.at != r.size) ff(std::to_string(r.size - r.at) + " unexpected bytes after the font");
    }
    return pack;
}

const char* param_precision_name(ParamPrecision p) {
    return p == ParamPrecision::Fp16 ? "fp16" : "fp32";
}

std::string param_storage_name(const ParamStorage& s) {
    return std::string(param_precision_name(s.precision)) + (s.compressed ? "+zlib" : "");
}

ParamPrecision parse_param_precision(const std::string& name) {
    if (name == "fp32") return ParamPrecision::Fp32;
    if (name == "fp16") return ParamPrecision::Fp16;
    throw Error(ErrorKind::InvalidArgument,
                "parameter precision '" + name + "' is not fp32 or fp16");
}

std::vector<float> stored_params(const std::vector<float>& params, ParamPrecision precision) {
    if (precision == ParamPrecision::Fp32) return params;
    std::vector<float> out(params.size());
    for (std::size_t i = 0; i < params.size(); ++i)
        out[i] = half_to_float(float_to_half(params[i]));
    return out;
}

NocPack read_nocpack(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) throw Error(ErrorKind::FileNotFound, path + ": pack file not found");
    Fail fail{ErrorKind::PackFormat, path};
    if (fs::is_directory(st)) fail("is a directory, not a pack file");
    if (!fs::is_regular_file(st)) fail("is not a regular file"); // a FIFO would block
    std::uint64_t size = fs::file_size(path, ec);
    if (ec) throw Error(ErrorKind::FileNotFound, path + ": cannot read: " + ec.message());
    if (size < kHeaderSize)
        fail("truncated: " + std::to_string(size) + " bytes, shorter than the " +
             std::to_string(kHeaderSize) + "-byte header");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(ErrorKind::FileNotFound, path + ": cannot open pack file");
    auto read_into = [&](std::uint8_t* dst, std::uint64_t n) {
        in.read(reinterpret_cast<char*>(dst), static_cast<std::streamsize>(n));
        if (static_cast<std::uint64_t>(in.gcount()) != n)
            throw Error(ErrorKind::Io, path + ": read " + std::to_string(in.gcount()) + " of " +
                                           std::to_string(n) + " bytes");
    };
    // The header first: a file that is no pack (or claims another size) costs 64 bytes.
    std::uint8_t header[kHeaderSize];
    read_into(header, kHeaderSize);
    check_header(fail, header, size);
    if (size > memory_budget())
        fail("a pack of " + std::to_string(size) + " bytes is larger than this machine's memory");
    std::vector<std::uint8_t> file;
    try {
        file.resize(static_cast<std::size_t>(size));
    } catch (const std::bad_alloc&) {
        throw Error(ErrorKind::Io,
                    path + ": out of memory allocating " + std::to_string(size) + " bytes");
    }
    std::memcpy(file.data(), header, kHeaderSize);
    read_into(file.data() + kHeaderSize, size - kHeaderSize);
    return parse_nocpack(file.data(), file.size(), path);
}

double glyph_em_texels(const NocPack& pack, std::size_t glyph) {
    const double em = pack.glyphs.at(glyph).fit_scale * pack.units_per_em;
    return em > 0 ? em : 0.0;
}

} // namespace noc

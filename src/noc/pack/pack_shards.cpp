#include "noc/pack/pack_shards.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

namespace noc {

namespace {

[[noreturn]] void bad(const std::string& what) {
    throw Error(ErrorKind::InvalidArgument, what);
}

} // namespace

std::string pack_header_difference(const NocPack& a, const NocPack& b,
                                   const std::vector<std::string>& ignored_notes) {
    auto notes = [&](const NocPack& p) {
        std::vector<std::pair<std::string, std::string>> n;
        for (const auto& kv : p.notes)
            if (std::find(ignored_notes.begin(), ignored_notes.end(), kv.first) ==
                ignored_notes.end())
                n.push_back(kv);
        return n;
    };
    const bool settings = a.has_training == b.has_training &&
                          (!a.has_training || same_training(a.training, b.training));
    // Each difference named by its field, the most specific first: two faces of one collection
    // differ in their names too, two builds of one font in their hash.
    if (a.has_font_identity != b.has_font_identity)
        return "the font differs (one pack records its font file, the other does not)";
    if (a.has_font_identity && a.font.face_index != b.font.face_index)
        return "the font's face index differs";
    if (a.has_font_identity &&
        (a.font.sha256 != b.font.sha256 || a.font.file_size != b.font.file_size))
        return "the font file's SHA-256 differs";
    if (a.font_name != b.font_name || a.font_family != b.font_family ||
        a.units_per_em != b.units_per_em || a.font_file != b.font_file)
        return "the font differs";
    if (a.config != b.config) return "the model configuration differs";
    if (a.texture_size != b.texture_size) return "the texture size differs";
    if (a.margin != b.margin) return "the margin differs";
    if (a.spread != b.spread) return "the spread differs";
    if (!settings) return "the training settings differ";
    if (a.storage.precision != b.storage.precision || a.storage.compressed != b.storage.compressed)
        return "the parameter storage differs";
    if (notes(a) != notes(b)) return "the notes (device or image phase) differ";
    return {};
}

PackShard parse_pack_shard(const std::string& text) {
    const std::string usage =
        "--shard '" + text + "': expected K/N with 1 <= K <= N <= " + std::to_string(kMaxShards);
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos || text.size() > 32) bad(usage);
    auto number = [&](const std::string& s) {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) bad(usage);
        errno = 0;
        unsigned long v = std::strtoul(s.c_str(), nullptr, 10);
        if (errno != 0 || v < 1 || v > kMaxShards) bad(usage);
        return static_cast<std::uint32_t>(v);
    };
    PackShard s{number(text.substr(0, slash)), number(text.substr(slash + 1))};
    if (s.index > s.count) bad(usage);
    return s;
}

std::string pack_shard_name(const PackShard& s) {
    return std::to_string(s.index) + "/" + std::to_string(s.count);
}

std::vector<std::uint32_t> shard_positions(std::uint32_t total, const PackShard& s) {
    if (s.index < 1 || s.index > s.count || s.count > kMaxShards)
        bad("shard " + pack_shard_name(s) + " is out of range");
    std::vector<std::uint32_t> out;
    for (std::uint64_t i = s.index - 1; i < total; i += s.count)
        out.push_back(static_cast<std::uint32_t>(i));
    return out;
}

bool pack_shard_of(const NocPack& pack, PackShard& shard) {
    for (const auto& kv : pack.notes)
        if (kv.first == kShardNote) {
            shard = parse_pack_shard(kv.second);
            return true;
        }
    return false;
}

NocPack merge_pack_shards(const std::vector<NocPack>& parts,
                          const std::vector<std::string>& labels) {
    if (parts.empty()) bad("merge: no parts");
    if (labels.size() != parts.size()) bad("merge: one label per part");
    std::vector<PackShard> shards(parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i)
        if (!pack_shard_of(parts[i], shards[i]))
            bad(labels[i] + ": not a part of a sharded bake (no '" + kShardNote + "' note)");
    const std::uint32_t N = shards[0].count;
    // by_index[K - 1]: the part holding slice K.
    std::vector<long> by_index(N, -1);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (shards[i].count != N)
            bad(labels[i] + ": slice " + pack_shard_name(shards[i]) + ", but " + labels[0] +
                " is one of " + std::to_string(N));
        long& at = by_index[shards[i].index - 1];
        if (at >= 0)
            bad(labels[i] + ": slice " + pack_shard_name(shards[i]) + " is also " +
                labels[std::size_t(at)]);
        at = static_cast<long>(i);
        const std::string what = pack_header_difference(parts[0], parts[i], {kShardNote});
        if (!what.empty()) bad(labels[i] + ": " + what + " from " + labels[0] + "'s");
    }
    for (std::uint32_t k = 0; k < N; ++k)
        if (by_index[k] < 0) bad("merge: slice " + pack_shard_name({k + 1, N}) + " is missing");
    std::uint64_t total64 = 0;
    for (const NocPack& p : parts)
        total64 += p.glyphs.size();
    if (total64 > 10000000) bad("merge: too many glyphs");
    const std::uint32_t total = static_cast<std::uint32_t>(total64);
    const std::size_t S2 = std::size_t(parts[0].texture_size) * parts[0].texture_size;
    for (std::uint32_t k = 0; k < N; ++k) {
        const std::size_t i = std::size_t(by_index[k]);
        if (parts[i].glyphs.size() != shard_positions(total, {k + 1, N}).size())
            bad(labels[i] + ": slice " + pack_shard_name({k + 1, N}) + " of " +
                std::to_string(total) + " glyphs holds " +
                std::to_string(shard_positions(total, {k + 1, N}).size()) + ", not " +
                std::to_string(parts[i].glyphs.size()));
    }

    NocPack out = parts[0];
    out.notes.erase(std::remove_if(out.notes.begin(), out.notes.end(),
                                   [](const auto& kv) { return kv.first == kShardNote; }),
                    out.notes.end());
    out.glyphs.assign(total, PackGlyph{});
    out.masks.assign(std::size_t(total) * S2, 0);
    const CacheBufferLayout layout(out.config, total);
    out.params.assign(layout.total_floats(), 0.0f);
    for (std::uint32_t k = 0; k < N; ++k) {
        const NocPack& p = parts[std::size_t(by_index[k])];
        const CacheBufferLayout part_layout(p.config, static_cast<std::uint32_t>(p.glyphs.size()));
        const std::vector<std::uint32_t> at = shard_positions(total, {k + 1, N});
        for (std::size_t j = 0; j < at.size(); ++j) {
            out.glyphs[at[j]] = p.glyphs[j];
            std::copy(p.masks.begin() + std::ptrdiff_t(j * S2),
                      p.masks.begin() + std::ptrdiff_t((j + 1) * S2),
                      out.masks.begin() + std::ptrdiff_t(at[j] * S2));
            layout.scatter_model(at[j],
                                 part_layout.gather_model(static_cast<std::uint32_t>(j), p.params),
                                 out.params);
        }
    }
    return out;
}

} // namespace noc

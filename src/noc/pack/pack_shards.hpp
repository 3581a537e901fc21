#pragma once
// Sharded bakes (docs/design.md, "Sharded bakes"): `noc bake --shard K/N` trains the K-th of N
// deterministic slices of a glyph set into a part pack, and merge_pack_shards joins the N parts
// into the pack one process would have written, byte for byte: a glyph's model does not depend
// on the glyphs trained beside it, and nothing in a pack depends on when or in how many
// processes it was made. Slice K holds the glyphs at positions K - 1, K - 1 + N, K - 1 + 2N, ...
// of the set (interleaved, so every slice gets a share of each range of the font).
#include "noc/export/noc_pack_export.h"
#include "noc/pack/nocpack.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

constexpr std::uint32_t kMaxShards = 100000;

struct NOC_PACK_EXPORT PackShard {
    std::uint32_t index = 1; // K, 1-based
    std::uint32_t count = 1; // N
};

// "K/N" with 1 <= K <= N <= kMaxShards; throws InvalidArgument naming the text.
NOC_PACK_EXPORT PackShard parse_pack_shard(const std::string& text);
NOC_PACK_EXPORT std::string pack_shard_name(const PackShard& shard); // "K/N"
// The positions of a set of `total` glyphs that slice `shard` holds, in order.
NOC_PACK_EXPORT std::vector<std::uint32_t> shard_positions(std::uint32_t total,
                                                           const PackShard& shard);

// The note a part pack carries ("shard" = "K/N"), and the part's shard read back from it (false
// when the pack is no part).
constexpr const char* kShardNote = "shard";
NOC_PACK_EXPORT bool pack_shard_of(const NocPack& pack, PackShard& shard);

// What differs between two packs apart from their glyphs, masks, parameters and the notes named
// in `ignored_notes` ("the font", "the model configuration", ...), or "" when nothing does.
NOC_PACK_EXPORT std::string pack_header_difference(const NocPack& a, const NocPack& b,
                                                   const std::vector<std::string>& ignored_notes);

// The parts (in any order) joined: every slice of one N exactly once, and everything but the
// glyphs the same in all of them (font, model, settings, storage, notes). Throws
// InvalidArgument naming the part (labels[i], e.g. its file) and what differs or is missing.
NOC_PACK_EXPORT NocPack merge_pack_shards(const std::vector<NocPack>& parts,
                                          const std::vector<std::string>& labels);

} // namespace noc

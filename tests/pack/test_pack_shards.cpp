// Sharded bakes: the slices, and the parts joined back into the whole pack, with every way the
// parts can fail to fit together refused by name.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pack/pack_shards.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

using namespace noc;

namespace {

// Slice `shard` of `whole` cut by hand (glyph i of the whole at position j of the part when
// i = K - 1 + j N), with its note: what `noc bake --shard` writes.
NocPack cut(const NocPack& whole, PackShard shard) {
    NocPack p = whole;
    p.glyphs.clear();
    p.masks.clear();
    const std::size_t S2 = std::size_t(whole.texture_size) * whole.texture_size;
    const std::uint32_t total = static_cast<std::uint32_t>(whole.glyphs.size());
    std::vector<std::uint32_t> at;
    for (std::uint32_t i = shard.index - 1; i < total; i += shard.count)
        at.push_back(i);
    const CacheBufferLayout from(whole.config, total),
        to(whole.config, static_cast<std::uint32_t>(at.size()));
    p.params.assign(to.total_floats(), 0.0f);
    for (std::uint32_t j = 0; j < at.size(); ++j) {
        p.glyphs.push_back(whole.glyphs[at[j]]);
        p.masks.insert(p.masks.end(), whole.masks.begin() + std::ptrdiff_t(at[j] * S2),
                       whole.masks.begin() + std::ptrdiff_t((at[j] + 1) * S2));
        to.scatter_model(j, from.gather_model(at[j], whole.params), p.params);
    }
    p.notes.push_back({kShardNote, pack_shard_name(shard)});
    return p;
}

NocPack whole_pack() {
    NocPack p = test::random_glyph_pack(
        "Arimo-Regular.ttf",
        test::prepared_glyphs("Arimo-Regular.ttf",
                              {U'A', U'B', U'C', U'D', U'E', U'F', U'G', U'H', U'I', U'J', U'K'}),
        5);
    p.notes = {{"device", "test"}};
    p.has_training = true;
    return p;
}

} // namespace

TEST_CASE("shard names and slices", "[pack][shards]") {
    PackShard s = parse_pack_shard("3/4");
    CHECK(s.index == 3);
    CHECK(s.count == 4);
    CHECK(pack_shard_name(s) == "3/4");
    CHECK(shard_positions(10, s) == std::vector<std::uint32_t>{2, 6});
    CHECK(shard_positions(2, s).empty());
    // Every position in exactly one slice.
    std::vector<int> seen(23, 0);
    for (std::uint32_t k = 1; k <= 5; ++k)
        for (std::uint32_t i : shard_positions(23, {k, 5}))
            ++seen[i];
    CHECK(std::count(seen.begin(), seen.end(), 1) == 23);
    for (const char* bad : {"0/4", "5/4", "4", "/4", "1/", "a/b", "1/4x", "-1/4", "1/100001",
                            "99999999999999999999/1", ""}) {
        INFO(bad);
        CHECK_THROWS_WITH(parse_pack_shard(bad), Catch::Contains("expected K/N"));
    }
}

TEST_CASE("the parts of a pack merge back into it, in any order", "[pack][shards]") {
    const NocPack whole = whole_pack();
    for (std::uint32_t n : {1u, 3u, 4u, 11u}) {
        std::vector<NocPack> parts;
        std::vector<std::string> labels;
        for (std::uint32_t k = n; k >= 1; --k) {
            parts.push_back(cut(whole, {k, n}));
            labels.push_back("part" + std::to_string(k));
        }
        NocPack m = merge_pack_shards(parts, labels);
        INFO(n << " parts");
        REQUIRE(m.glyphs.size() == whole.glyphs.size());
        for (std::size_t i = 0; i < m.glyphs.size(); ++i)
            CHECK(m.glyphs[i].codepoint == whole.glyphs[i].codepoint);
        CHECK(m.masks == whole.masks);
        CHECK(m.params == whole.params);
        CHECK(m.notes == whole.notes); // the shard note is gone
    }
}

TEST_CASE("parts that do not fit together are refused by name", "[pack][shards][errors]") {
    const NocPack whole = whole_pack();
    std::vector<NocPack> parts = {cut(whole, {1, 3}), cut(whole, {2, 3}), cut(whole, {3, 3})};
    const std::vector<std::string> labels = {"a.nocpack", "b.nocpack", "c.nocpack"};
    auto refused = [&](std::vector<NocPack> p, const std::string& what) {
        INFO(what);
        CHECK_THROWS_WITH(
            merge_pack_shards(p, std::vector<std::string>(
                                     labels.begin(), labels.begin() + std::ptrdiff_t(p.size()))),
            Catch::Contains(what));
    };
    refused({parts[0], parts[2]}, "slice 2/3 is missing");
    refused({parts[0], parts[1], parts[1]}, "c.nocpack: slice 2/3 is also b.nocpack");
    std::vector<NocPack> p = parts;
    p[1].notes.back().second = "2/4";
    refused(p, "b.nocpack: slice 2/4, but a.nocpack is one of 3");
    p = parts;
    p[2].config.hidden = 32;
    refused(p, "c.nocpack: the model configuration differs");
    p = parts;
    p[1].training.seed = 7;
    refused(p, "b.nocpack: the training settings differ");
    p = parts;
    p[1].notes[0].second = "another device";
    refused(p, "b.nocpack: the notes (device or image phase) differ");
    p = parts;
    p[2].font_name = "Other-Regular";
    refused(p, "c.nocpack: the font differs");
    // Each field that makes another bake named by itself (two faces of one collection, two
    // builds of one font under one name, the SDF's margin and spread).
    for (NocPack& part : parts)
        part.has_font_identity = true;
    p = parts;
    p[1].font.face_index = 1;
    p[1].font_name = "Other-Regular"; // another face's name too: the face index is named
    refused(p, "b.nocpack: the font's face index differs");
    p = parts;
    p[2].font.sha256[31] ^= 1;
    refused(p, "c.nocpack: the font file's SHA-256 differs");
    p = parts;
    p[2].font.file_size += 1;
    refused(p, "c.nocpack: the font file's SHA-256 differs");
    p = parts;
    p[1].has_font_identity = false;
    refused(p, "b.nocpack: the font differs");
    p = parts;
    p[1].margin = 6;
    refused(p, "b.nocpack: the margin differs");
    p = parts;
    p[2].spread = 8;
    refused(p, "c.nocpack: the spread differs");
    p = parts;
    p[2].texture_size = 32;
    refused(p, "c.nocpack: the texture size differs");
    p = parts;
    p[2].storage.precision = ParamPrecision::Fp16;
    refused(p, "the parameter storage differs");
    p = parts;
    p[0].notes.pop_back();
    refused(p, "a.nocpack: not a part of a sharded bake");
    // A part that holds fewer glyphs than its slice of the whole.
    p = parts;
    p[0].glyphs.pop_back();
    p[0].masks.resize(p[0].glyphs.size() * 64 * 64);
    refused(p, "a.nocpack: slice 1/3 of 10 glyphs holds 4, not 3");
}

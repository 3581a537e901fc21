// noc merge: the part packs of a sharded bake (noc bake --shard K/N) joined into the pack one
// process would have baked, byte for byte (pack/pack_shards.hpp).
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/pack/pack_shards.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <cstdio>
#include <memory>

namespace noc::cli {

namespace {

struct MergeArgs {
    std::vector<std::string> parts;
    std::string out;
};

int run_merge(const MergeArgs& a) {
    if (a.parts.size() > kMaxShards) fail("more parts than a bake has shards");
    std::vector<NamedFile> part_files;
    for (const std::string& p : a.parts)
        part_files.push_back({"PARTS", p});
    check_output_set({{"-o", a.out}}, part_files);
    PendingOutput pack_file(a.out, a.parts);
    std::vector<NocPack> parts;
    for (const std::string& p : a.parts)
        parts.push_back(read_nocpack(p));
    NocPack merged = merge_pack_shards(parts, a.parts);
    write_nocpack(pack_file, merged);
    std::printf("wrote %s: %zu glyphs from %zu parts\n", a.out.c_str(), merged.glyphs.size(),
                parts.size());
    return 0;
}

} // namespace

Command merge_command() {
    return {"merge", "the parts of a sharded bake (bake --shard K/N) joined into one pack",
            "Every slice 1..N exactly once, in any order; the parts must agree on everything but\n"
            "their glyphs. The result is the pack one `noc bake` of the whole set writes.",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<MergeArgs>();
                app.add_option("PARTS", a->parts, "the part packs")->required();
                add_out(app, a->out, "FONT.nocpack", "the pack to write");
                return [a] { return run_merge(*a); };
            }};
}

} // namespace noc::cli

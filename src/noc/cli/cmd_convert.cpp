// noc convert: a pack rewritten with another parameter storage (fp16, zlib), nothing retrained.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/output_set.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace noc::cli {

namespace {

struct ConvertArgs {
    std::string pack, out, precision;
    bool compress = false, no_compress = false;
};

int run_convert(const ConvertArgs& a) {
    check_output_set({{"-o", a.out}}, {{"PACK", a.pack}});
    PendingOutput pack_file(a.out, {a.pack});
    NocPack pack = read_nocpack(a.pack);
    const ParamStorage before = pack.storage;
    if (!a.precision.empty()) pack.storage.precision = parse_param_precision(a.precision);
    if (a.compress) pack.storage.compressed = true;
    if (a.no_compress) pack.storage.compressed = false;
    write_nocpack(pack_file, pack);
    const auto in_bytes = std::filesystem::file_size(a.pack);
    const auto out_bytes = std::filesystem::file_size(a.out);
    const double glyphs = pack.glyphs.empty() ? 1.0 : double(pack.glyphs.size());
    std::printf("wrote %s: %zu glyphs, parameters %s -> %s, %llu -> %llu bytes (%.0f -> %.0f "
                "a glyph)\n",
                a.out.c_str(), pack.glyphs.size(), param_storage_name(before).c_str(),
                param_storage_name(pack.storage).c_str(), static_cast<unsigned long long>(in_bytes),
                static_cast<unsigned long long>(out_bytes), double(in_bytes) / glyphs,
                double(out_bytes) / glyphs);
    return 0;
}

} // namespace

Command convert_command() {
    return {"convert", "a pack rewritten with its parameters stored otherwise (fp16, zlib)",
            "Nothing is retrained: fp16 rounds each parameter to the nearest half (half the\n"
            "bytes), zlib compresses them losslessly. What is not asked for stays as it was.",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<ConvertArgs>();
                app.add_option("PACK", a->pack, "the pack to read")->required();
                add_out(app, a->out, "OUT.nocpack", "the pack to write");
                add_choice(app, "--precision", a->precision, {"fp32", "fp16"},
                           "how the parameters are stored (default: as they were)");
                auto* on = app.add_flag("--compress", a->compress, "zlib-compress the parameters");
                auto* off = app.add_flag("--no-compress", a->no_compress,
                                         "store the parameters uncompressed");
                on->excludes(off);
                return [a] { return run_convert(*a); };
            }};
}

} // namespace noc::cli

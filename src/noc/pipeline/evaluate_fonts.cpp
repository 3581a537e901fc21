#include "noc/pipeline/evaluate_fonts.hpp"

#include "noc/pipeline/pack_font.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <map>

namespace noc {

std::vector<EvalFont> evaluation_fonts(Runtime& runtime, const std::vector<std::string>& fonts,
                                       const std::vector<std::string>& packs,
                                       const std::vector<char32_t>& chars,
                                       const std::vector<EvalMethod>& methods,
                                       const BakeOptions& bake_options,
                                       const std::function<void(const std::string&)>& note) {
    const bool noc = std::find(methods.begin(), methods.end(), EvalMethod::Noc) != methods.end();
    // Packs by font name, when given.
    std::map<std::string, NocPack> by_font;
    std::map<std::string, std::string> pack_paths;
    for (const std::string& p : packs) {
        NocPack pack = read_nocpack(p);
        pack_paths[pack.font_name] = p;
        by_font[pack.font_name] = std::move(pack);
    }
    // Every font and its glyphs read (and a font without a pack refused) before any bake.
    std::vector<EvalFont> runs;
    std::vector<std::size_t> to_bake;
    for (const std::string& path : fonts) {
        FontFace font(path);
        EvalFont run;
        run.stem = font.stem();
        auto it = by_font.find(run.stem);
        if (it != by_font.end()) {
            // The references are fitted as the pack's models were, from the same font file.
            check_pack_font(it->second, pack_paths[run.stem], font.bytes(), path);
            run.pack = it->second;
            run.glyphs = prepare_glyphs(font, chars, static_cast<int>(run.pack.texture_size),
                                        run.pack.margin);
        } else {
            run.glyphs = prepare_glyphs(font, chars);
            if (noc && !by_font.empty())
                throw Error(ErrorKind::InvalidArgument, "no pack for font " + run.stem);
            if (noc) to_bake.push_back(runs.size());
        }
        runs.push_back(std::move(run));
    }
    for (std::size_t i : to_bake) {
        EvalFont& run = runs[i];
        if (note)
            note("baking " + run.stem + " (" + std::to_string(run.glyphs.size()) + " glyphs, " +
                 std::to_string(bake_options.training.iterations) + " iterations)");
        FontFace font(fonts[i]);
        run.pack = bake(runtime, font, run.glyphs, bake_options).pack;
    }
    return runs;
}

} // namespace noc

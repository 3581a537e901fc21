// noc info: what a pack holds, as text or (--json) as JSON for programs.
#include "noc/cli/commands.hpp"
#include "noc/cli/info_json.hpp"
#include "noc/cli/options.hpp"
#include "noc/font/font_face.hpp"
#include "noc/font/sha256.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/text_checks.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace noc::cli {

namespace {

struct InfoArgs {
    std::string pack;
    bool glyphs = false, json = false;
};

int run_info(const InfoArgs& a) {
    NocPack p = read_nocpack(a.pack);
    if (a.json) {
        std::fputs(pack_info_json(a.pack, p).c_str(), stdout);
        return 0;
    }
    CacheBufferLayout layout(p.config, static_cast<std::uint32_t>(p.glyphs.size()));
    // Pack strings are validated on read; printable() is the second line of defence for a
    // terminal, and the path came from the user's shell.
    std::printf("%s\n", printable(a.pack).c_str());
    std::printf("  font: %s (%s), %g units per em\n", printable(p.font_name).c_str(),
                printable(p.font_family).c_str(), p.units_per_em);
    if (p.has_font_identity) {
        const PackFontIdentity& f = p.font;
        Sha256 digest;
        std::copy(f.sha256.begin(), f.sha256.end(), digest.begin());
        std::printf("  font style: %s, PostScript name %s, face %u\n", printable(f.style).c_str(),
                    printable(f.postscript_name).c_str(), f.face_index);
        std::printf("  line metrics (font units): ascender %g, descender %g, line gap %g, line "
                    "height %g, underline position %g, thickness %g\n",
                    f.ascender, f.descender, f.line_gap, f.line_height, f.underline_position,
                    f.underline_thickness);
        std::printf("  font file: %llu bytes, SHA-256 %s, %s\n",
                    static_cast<unsigned long long>(f.file_size), sha256_hex(digest).c_str(),
                    p.font_file.empty() ? "not embedded" : "embedded");
    } else {
        std::printf("  font file: not recorded (format version 1 or 2, or made without a font)\n");
    }
    std::printf("  glyphs: %zu, textures %ux%u, margin %g, spread %g texels\n", p.glyphs.size(),
                p.texture_size, p.texture_size, p.margin, p.spread);
    std::printf("  model: %s\n", p.config.describe().c_str());
    std::printf("  cache buffer: %zu components, %.2f MiB\n", layout.components().size(),
                double(layout.total_bytes()) / (1 << 20));
    std::printf("  parameters stored as %s\n", param_storage_name(p.storage).c_str());
    if (p.has_training) {
        const TrainSettings& t = p.training;
        std::printf("  training: %d iterations, batch %d, seed %llu, lr %g x %g every %d, Adam "
                    "%g/%g/%g, smooth L1 beta %g, mix %g/%g/%g, %d near + %d band samples, near "
                    "offset %g\n",
                    t.iterations, t.batch, static_cast<unsigned long long>(t.seed), t.lr,
                    t.lr_decay, t.decay_every, t.adam.beta1, t.adam.beta2, t.adam.eps, t.huber_beta,
                    100 * t.frac_centres, 100 * t.frac_near,
                    100 * (1 - t.frac_centres - t.frac_near), t.samples.near, t.samples.band,
                    t.samples.near_offset);
    }
    for (const auto& kv : p.notes)
        std::printf("  %s: %s\n", printable(kv.first).c_str(), printable(kv.second).c_str());
    std::string cps;
    for (const PackGlyph& g : p.glyphs) {
        char32_t c = g.codepoint;
        if (c == kNoCodepoint)
            cps += "[glyph " + std::to_string(g.glyph_index) + "]";
        else if (c >= 0x20 && c < 0x7F)
            cps += static_cast<char>(c);
        else
            cps += "[" + codepoint_label(c) + "]";
    }
    std::printf("  characters: %s\n", cps.c_str());
    if (a.glyphs)
        for (const PackGlyph& g : p.glyphs)
            std::printf("  %s glyph %u: advance %g, bearing (%g, %g), size %gx%g, fit scale %g "
                        "offset (%g, %g)\n",
                        g.codepoint == kNoCodepoint ? "(no code point)"
                                                    : codepoint_label(g.codepoint).c_str(),
                        g.glyph_index, g.advance, g.bearing_x, g.bearing_y, g.width, g.height,
                        g.fit_scale, g.fit_offset_x, g.fit_offset_y);
    return 0;
}

} // namespace

Command info_command() {
    return {"info", "what a pack holds: its glyphs, model, training and font", "",
            [](CLI::App& app) -> std::function<int()> {
                auto a = std::make_shared<InfoArgs>();
                app.add_option("PACK", a->pack, "the pack file")->required();
                app.add_flag("--glyphs", a->glyphs, "a line per glyph: its metrics and fit");
                app.add_flag("--json", a->json,
                             "everything as one JSON object (glyphs included), for programs");
                return [a] { return run_info(*a); };
            }};
}

} // namespace noc::cli

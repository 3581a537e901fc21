#include "noc/pipeline/refine.hpp"

#include "noc/pipeline/pack_font.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace noc {

std::string image_phase_note(const ImagePhaseSettings& s) {
    std::ostringstream o;
    o << s.iterations << " iterations, weight " << s.weight << ", lr " << s.lr << " x "
      << s.lr_final << ", pixels " << s.frac_pixels << " of each batch, frames " << s.display_size
      << " px + " << s.random_sizes << " random sizes";
    return o.str();
}

NocPack refine_pack(Runtime& rt, const NocPack& pack, const FontFace& font,
                    const RefineOptions& options, const BakeProgressFn& progress) {
    if (!pack.has_training)
        throw Error(ErrorKind::InvalidArgument,
                    "refine: the pack records no training settings to refine with");
    if (options.image.iterations < 1)
        throw Error(ErrorKind::InvalidArgument, "refine: the image phase needs iterations");
    if (options.group < 0) throw Error(ErrorKind::InvalidArgument, "refine: negative group size");
    TrainSettings ts = pack.training;
    ts.iterations = 0;
    ts.image = options.image;
    Trainer trainer(rt, pack.config, ts); // validates before any work
    // One note of each kind a refine writes, replacing the last refine's: a pack refined again
    // and again keeps its note count, and one with no room left is refused before training.
    const auto is_refine_note = [](const std::pair<std::string, std::string>& n) {
        return n.first == "image_phase" || n.first == "refine_seconds";
    };
    const std::size_t kept =
        pack.notes.size() -
        std::size_t(std::count_if(pack.notes.begin(), pack.notes.end(), is_refine_note));
    if (kept + 2 > kMaxPackNotes)
        throw Error(ErrorKind::InvalidArgument,
                    "refine: the pack has " + std::to_string(pack.notes.size()) +
                        " notes; with the refine's image_phase and refine_seconds that is " +
                        std::to_string(kept + 2) + ", more than a pack holds (" +
                        std::to_string(kMaxPackNotes) + ")");
    const int S = static_cast<int>(pack.texture_size);
    const double spread = pack.spread;

    // The pack's font (by its SHA-256 where the pack records one), and its glyphs again from
    // it, fitted as the pack fitted them (which also catches another font for older packs).
    check_pack_font(pack, "the pack", font.bytes(), font.path());
    std::vector<PreparedGlyph> glyphs;
    glyphs.reserve(pack.glyphs.size());
    for (const PackGlyph& pg : pack.glyphs) {
        const char32_t cp = pg.codepoint == kNoCodepoint ? 0 : pg.codepoint;
        glyphs.push_back(prepare_glyph_index(font, pg.glyph_index, cp, S, pack.margin));
        const GlyphFit& fit = glyphs.back().fit;
        auto near = [](double a, double b) {
            return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b));
        };
        if (!near(fit.scale, pg.fit_scale) || !near(fit.offset.x, pg.fit_offset_x) ||
            !near(fit.offset.y, pg.fit_offset_y))
            throw Error(ErrorKind::InvalidArgument,
                        font.path() + ": glyph " + std::to_string(pg.glyph_index) +
                            " fits differently from the pack's (another font?)");
    }

    NocPack out = pack;
    const double seconds = train_in_groups(trainer, pack.config, glyphs, options.group, S, spread,
                                           &pack.params, out.params, progress);
    out.notes.erase(std::remove_if(out.notes.begin(), out.notes.end(), is_refine_note),
                    out.notes.end());
    out.notes.push_back({"image_phase", image_phase_note(options.image)});
    std::ostringstream o;
    o << seconds;
    out.notes.push_back({"refine_seconds", o.str()});
    return out;
}

} // namespace noc

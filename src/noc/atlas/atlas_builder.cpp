#include "noc/atlas/atlas_builder.hpp"

#include "noc/atlas/msdf_fields.hpp"

#include "noc/text/shaping_font.hpp"

#include "noc/runtime/errors.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace noc {

namespace {

constexpr std::size_t kMaxAtlasGlyphs = 65536;

void check_count(std::size_t n) {
    if (n == 0) throw Error(ErrorKind::InvalidArgument, "atlas: no glyphs");
    if (n > kMaxAtlasGlyphs)
        throw Error(ErrorKind::InvalidArgument,
                    "atlas: more than " + std::to_string(kMaxAtlasGlyphs) + " glyphs");
}

AtlasGlyph glyph_of(const GlyphOutline& o) {
    AtlasGlyph g;
    g.codepoint = static_cast<std::uint32_t>(o.codepoint);
    g.glyph_index = o.glyph_index;
    g.advance = o.metrics.advance;
    g.bounds = o.shape.contours.empty() ? Bounds{} : o.bounds;
    return g;
}

void add_metrics_and_kerning(Atlas& a, const FontFace& font, const AtlasOptions& options) {
    a.font_family = font.family();
    const ShapingFont shaping(font.bytes(), font.path(), font.face_index());
    a.metrics = line_metrics(shaping);
    if (!options.kerning) return;
    std::vector<KerningGlyph> kg;
    for (const AtlasGlyph& g : a.layout.glyphs)
        kg.push_back({g.codepoint, g.glyph_index});
    a.kerning = kerning_pairs(shaping, kg, &a.kerning_truncated);
}

std::vector<char32_t> unique_chars(const std::vector<char32_t>& chars) {
    std::vector<char32_t> out;
    std::set<char32_t> seen;
    for (char32_t c : chars)
        if (seen.insert(c).second) out.push_back(c);
    return out;
}

// The characters asked for and the space (when the font has one and it was not asked for):
// text needs its advance, and it costs no box.
std::vector<char32_t> with_space(const FontFace& font, std::vector<char32_t> chars) {
    bool has = false;
    for (char32_t c : chars)
        has = has || c == U' ';
    if (!has && font.has_char(U' ')) chars.push_back(U' ');
    return chars;
}

// The multi-channel fields of glyphs with boxes from their outlines (font units).
AtlasImages coloured_fields(Runtime& rt, const AtlasLayout& layout,
                            const std::vector<Shape>& outlines) {
    std::vector<ColouredBoxShape> shapes(outlines.size());
    const bool white = layout.settings.type == AtlasType::Psdf;
    for (std::size_t i = 0; i < outlines.size(); ++i)
        if (layout.glyphs[i].has_box())
            shapes[i] = coloured_box_shape(layout, layout.glyphs[i], outlines[i], white);
    return msdf_atlas_fields(rt, layout, shapes);
}

} // namespace

Atlas atlas_from_font(Runtime& rt, const FontFace& font, const std::vector<char32_t>& chars_in,
                      const AtlasOptions& options) {
    check_atlas_settings(options.settings);
    std::vector<char32_t> chars = with_space(font, unique_chars(chars_in));
    check_count(chars.size());
    std::vector<GlyphOutline> outlines;
    std::vector<AtlasGlyph> glyphs;
    for (char32_t c : chars) {
        outlines.push_back(font.load_char(c));
        glyphs.push_back(glyph_of(outlines.back()));
    }
    Atlas a;
    a.layout = layout_atlas(std::move(glyphs), font.units_per_em(), options.settings);
    if (options.settings.type == AtlasType::Sdf) {
        std::vector<PreparedShape> shapes(outlines.size());
        for (std::size_t i = 0; i < outlines.size(); ++i)
            if (a.layout.glyphs[i].has_box())
                shapes[i] = box_shape(a.layout, a.layout.glyphs[i], outlines[i].shape);
        a.images = exact_atlas_fields(rt, a.layout, shapes);
    } else {
        std::vector<Shape> shapes;
        for (const GlyphOutline& o : outlines)
            shapes.push_back(o.shape);
        a.images = coloured_fields(rt, a.layout, shapes);
    }
    add_metrics_and_kerning(a, font, options);
    return a;
}

Atlas atlas_from_pack(Runtime& rt, const NocPack& pack, const FontFace& font,
                      const std::vector<char32_t>& chars_in, const AtlasOptions& options,
                      PoolBackend backend) {
    check_atlas_settings(options.settings);
    if (std::abs(double(font.units_per_em()) - pack.units_per_em) > 1e-6)
        throw Error(ErrorKind::InvalidArgument,
                    font.path() + ": its units per em differ from the pack's: not the font the "
                                  "pack was baked from");
    // Pack glyph indices; kBlank for a blank glyph of the font (a space) the pack need not hold.
    constexpr std::uint32_t kBlank = 0xFFFFFFFFu;
    std::vector<std::uint32_t> picked;
    std::vector<char32_t> blanks;
    std::map<std::uint32_t, std::uint32_t> by_cp;
    for (std::uint32_t i = 0; i < pack.glyphs.size(); ++i)
        if (pack.glyphs[i].codepoint && pack.glyphs[i].codepoint != kNoCodepoint)
            by_cp.emplace(pack.glyphs[i].codepoint, i);
    auto is_blank = [&](char32_t c) {
        return font.has_char(c) && font.load_char(c).shape.contours.empty();
    };
    if (chars_in.empty()) {
        for (std::uint32_t i = 0; i < pack.glyphs.size(); ++i)
            picked.push_back(i);
        if (!by_cp.count(U' ') && is_blank(U' ')) {
            picked.push_back(kBlank);
            blanks.push_back(U' ');
        }
    } else {
        for (char32_t c : with_space(font, unique_chars(chars_in))) {
            auto it = by_cp.find(static_cast<std::uint32_t>(c));
            if (it != by_cp.end()) {
                picked.push_back(it->second);
            } else if (is_blank(c)) {
                picked.push_back(kBlank);
                blanks.push_back(c);
            } else {
                throw Error(ErrorKind::MissingGlyph,
                            "atlas: the pack has no glyph for " + codepoint_label(c));
            }
        }
    }
    check_count(picked.size());
    std::vector<AtlasGlyph> glyphs;
    std::vector<Shape> outlines; // font units, for the multi-channel types
    std::size_t next_blank = 0;
    for (std::uint32_t& i : picked) {
        if (i == kBlank) {
            glyphs.push_back(glyph_of(font.load_char(blanks[next_blank++])));
            outlines.emplace_back();
            i = 0; // no box: its field is never read
            continue;
        }
        const PackGlyph& pg = pack.glyphs[i];
        // The atlas's glyphs without a code point (ligatures, glyphs baked by index) hold 0.
        const char32_t cp = pg.codepoint == kNoCodepoint ? 0 : pg.codepoint;
        GlyphOutline o = font.load_glyph(pg.glyph_index, cp);
        bool same = std::fabs(o.metrics.advance - pg.advance) <= 0.5 &&
                    (cp == 0 || (font.has_char(cp) && font.glyph_index(cp) == pg.glyph_index));
        if (!same) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "glyph %u (%s) differs", pg.glyph_index,
                          cp ? codepoint_label(cp).c_str() : "no code point");
            throw Error(ErrorKind::InvalidArgument,
                        font.path() + ": not the font the pack was baked from (" + buf + ")");
        }
        glyphs.push_back(glyph_of(o));
        outlines.push_back(o.shape);
    }
    Atlas a;
    a.layout = layout_atlas(std::move(glyphs), pack.units_per_em, options.settings);
    const AtlasType type = options.settings.type;
    if (type == AtlasType::Sdf) {
        a.images = pack_atlas_fields(rt, a.layout, pack, picked, backend);
    } else {
        // The pack's models hold one channel, the true distance: the colour channels come from
        // the font's outlines (which the font must match, checked above), mtsdf's alpha from
        // the models.
        a.images = coloured_fields(rt, a.layout, outlines);
        if (type == AtlasType::Mtsdf) {
            AtlasImages alpha = pack_atlas_fields(rt, a.layout, pack, picked, backend);
            for (std::size_t p = 0; p < a.images.pages.size(); ++p)
                for (std::size_t k = 0; k < alpha.pages[p].size(); ++k)
                    a.images.pages[p][4 * k + 3] = alpha.pages[p][k];
        }
    }
    add_metrics_and_kerning(a, font, options);
    return a;
}

} // namespace noc

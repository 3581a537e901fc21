#include "noc/text/text_layout.hpp"

#include "noc/font/char_set.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/text_checks.hpp"

#include <hb.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace noc {

namespace {

template <typename T, void (*F)(T*)> struct Deleter {
    void operator()(T* p) const { F(p); }
};
using Buffer = std::unique_ptr<hb_buffer_t, Deleter<hb_buffer_t, hb_buffer_destroy>>;

std::vector<hb_feature_t> parse_features(const std::string& list) {
    std::vector<hb_feature_t> out;
    std::size_t i = 0;
    while (i < list.size()) {
        std::size_t j = list.find(',', i);
        if (j == std::string::npos) j = list.size();
        std::string f = list.substr(i, j - i);
        if (!f.empty()) {
            hb_feature_t feat;
            if (!hb_feature_from_string(f.c_str(), static_cast<int>(f.size()), &feat))
                throw Error(ErrorKind::InvalidArgument, "text: bad HarfBuzz feature '" + f + "'");
            out.push_back(feat);
        }
        i = j + 1;
    }
    return out;
}

} // namespace

TextLayout layout_text(const std::string& font_path, int face_index, const NocPack& pack,
                       const std::string& utf8, const TextStyle& style, float x, float y) {
    return layout_text(ShapingFont::from_file(font_path, face_index), pack, utf8, style, x, y);
}

TextLayout layout_text(const ShapingFont& shaping, const NocPack& pack, const std::string& utf8,
                       const TextStyle& style, float x, float y) {
    const std::string& font_path = shaping.label();
    if (!(style.size_px > 0) || style.size_px > 100000)
        throw Error(ErrorKind::InvalidArgument, "text: size out of range");
    if (utf8.size() > (1u << 20)) throw Error(ErrorKind::InvalidArgument, "text: more than 1 MiB");
    try {
        decode_utf8(utf8); // HarfBuzz would shape invalid bytes as U+FFFD
    } catch (const Error& e) {
        throw Error(ErrorKind::InvalidArgument, std::string("text: ") + e.what());
    }
    const unsigned upem = shaping.units_per_em();
    if (std::abs(double(upem) - pack.units_per_em) > 1e-6)
        throw Error(ErrorKind::InvalidArgument,
                    font_path + ": its units per em (" + std::to_string(upem) +
                        ") differ from the pack's: not the font the pack was baked from");
    hb_font_t* font = shaping.hb();
    // The same units per em is not the same font: every glyph of the pack must have the same
    // glyph index and advance in this font as in the one the pack was baked from.
    for (const PackGlyph& pg : pack.glyphs) {
        if (pg.codepoint == 0 || pg.codepoint == kNoCodepoint) continue;
        hb_codepoint_t gid = 0;
        bool has = hb_font_get_nominal_glyph(font, pg.codepoint, &gid);
        double advance = has ? hb_font_get_glyph_h_advance(font, gid) : 0;
        if (!has || gid != pg.glyph_index || std::fabs(advance - pg.advance) > 0.5) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "U+%04X is glyph %u with advance %g here, glyph %u with advance %g in "
                          "the pack",
                          static_cast<unsigned>(pg.codepoint), has ? gid : 0u, advance,
                          pg.glyph_index, pg.advance);
            throw Error(ErrorKind::InvalidArgument,
                        font_path + ": not the font the pack was baked from (" + buf + ")");
        }
    }
    Buffer buf(hb_buffer_create());
    hb_buffer_add_utf8(buf.get(), utf8.data(), static_cast<int>(utf8.size()), 0, -1);
    hb_buffer_guess_segment_properties(buf.get());
    std::vector<hb_feature_t> feats = parse_features(style.features);
    hb_shape(font, buf.get(), feats.data(), static_cast<unsigned>(feats.size()));
    unsigned n = 0;
    hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.get(), &n);
    hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf.get(), &n);

    std::map<std::uint32_t, std::uint32_t> by_gid;
    for (std::uint32_t i = 0; i < pack.glyphs.size(); ++i)
        by_gid.emplace(pack.glyphs[i].glyph_index, i);
    const double k = double(style.size_px) / upem; // pixels per font unit
    const double S = pack.texture_size;
    TextLayout out;
    bool any = false;
    double pen_x = 0, pen_y = 0;
    for (unsigned g = 0; g < n; ++g) {
        double ox = pen_x + pos[g].x_offset, oy = pen_y + pos[g].y_offset;
        pen_x += pos[g].x_advance;
        pen_y += pos[g].y_advance;
        auto it = by_gid.find(info[g].codepoint); // after shaping: the glyph index
        if (it == by_gid.end()) {
            hb_glyph_extents_t ext;
            bool has_ink = hb_font_get_glyph_extents(font, info[g].codepoint, &ext) &&
                           (ext.width != 0 || ext.height != 0);
            if (!has_ink) continue; // a space or another blank glyph
            char buf8[64];
            std::snprintf(buf8, sizeof buf8, "glyph %u (from byte %u of the text)",
                          info[g].codepoint, info[g].cluster);
            throw Error(ErrorKind::MissingGlyph, "text: the pack of " + printable(pack.font_name) +
                                                     " has no " + buf8 +
                                                     "; bake that character (a ligature with noc "
                                                     "bake --closure, or shape with -liga)");
        }
        const PackGlyph& pg = pack.glyphs[it->second];
        // The texture square [0, S]^2 in texels is, in font units about the glyph origin,
        // [(0 - offset) / scale, (S - offset) / scale].
        double cx = (0.5 * S - pg.fit_offset_x) / pg.fit_scale;
        double cy = (0.5 * S - pg.fit_offset_y) / pg.fit_scale;
        GlyphInstance inst;
        inst.texture = it->second;
        inst.x = static_cast<float>(x + (ox + cx) * k);
        inst.y = static_cast<float>(y - (oy + cy) * k);
        inst.size = static_cast<float>(S / pg.fit_scale * k);
        inst.depth = style.depth;
        std::copy(style.color, style.color + 4, inst.color);
        float h = 0.5f * inst.size;
        if (!any) {
            out.x0 = inst.x - h, out.x1 = inst.x + h, out.y0 = inst.y - h, out.y1 = inst.y + h;
            any = true;
        } else {
            out.x0 = std::min(out.x0, inst.x - h), out.x1 = std::max(out.x1, inst.x + h);
            out.y0 = std::min(out.y0, inst.y - h), out.y1 = std::max(out.y1, inst.y + h);
        }
        out.instances.push_back(inst);
    }
    out.advance = static_cast<float>(pen_x * k);
    return out;
}

} // namespace noc

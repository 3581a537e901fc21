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

// "'ffi' (U+0066 U+0066 U+0069)": the characters of a cluster, for a message.
std::string describe_chars(const std::string& utf8) {
    std::string codes;
    for (char32_t c : decode_utf8(utf8)) {
        char label[16];
        std::snprintf(label, sizeof label, "U+%04X", static_cast<unsigned>(c));
        codes += (codes.empty() ? "" : " ") + std::string(label);
    }
    return "'" + printable(utf8) + "' (" + codes;
}

// The baseline-to-baseline distance in font units: the pack's record of the font's line
// metrics, else the font's own (HarfBuzz: ascender - descender + line gap).
double line_height_units(const ShapingFont& shaping, const NocPack& pack) {
    if (pack.has_font_identity && pack.font.line_height > 0) return pack.font.line_height;
    hb_font_extents_t e{};
    hb_font_get_h_extents(shaping.hb(), &e);
    const double h = double(e.ascender) - e.descender + e.line_gap;
    return h > 0 ? h : shaping.units_per_em();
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
    std::map<std::uint32_t, std::uint32_t> by_gid;
    for (std::uint32_t i = 0; i < pack.glyphs.size(); ++i)
        by_gid.emplace(pack.glyphs[i].glyph_index, i);
    std::vector<hb_feature_t> feats = parse_features(style.features);
    const double k = double(style.size_px) / upem; // pixels per font unit
    const double S = pack.texture_size;
    // Lines one line height apart, rounded to whole pixels so every line is drawn as the same
    // text alone would be, shifted by whole rows.
    const double line_px = std::max(1.0, std::round(line_height_units(shaping, pack) * k));
    TextLayout out;
    bool any = false;
    double widest = 0;
    std::size_t line_start = 0;
    for (int line = 0; line_start <= utf8.size(); ++line) {
        std::size_t line_end = utf8.find('\n', line_start);
        if (line_end == std::string::npos) line_end = utf8.size();
        std::size_t len = line_end - line_start;
        if (len > 0 && utf8[line_start + len - 1] == '\r') --len; // a CRLF line end
        const double baseline = y + line * line_px;
        Buffer buf(hb_buffer_create());
        hb_buffer_add_utf8(buf.get(), utf8.data() + line_start, static_cast<int>(len), 0, -1);
        hb_buffer_guess_segment_properties(buf.get());
        hb_shape(font, buf.get(), feats.data(), static_cast<unsigned>(feats.size()));
        unsigned n = 0;
        hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.get(), &n);
        hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf.get(), &n);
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
                // The cluster's characters: from its first byte to the next cluster's.
                std::size_t first = info[g].cluster, last = len;
                for (unsigned j = 0; j < n; ++j)
                    if (info[j].cluster > first && info[j].cluster < last) last = info[j].cluster;
                char where[96];
                std::snprintf(where, sizeof where, ", byte %zu of the text)", line_start + first);
                const std::string cluster = utf8.substr(line_start + first, last - first);
                std::string hint = "; bake that character (a ligature with noc bake --closure, "
                                   "or shape with -liga)";
                // One character whose own glyph is baked: the font's shaping (a contextual
                // alternate, a localised form) chose another glyph for it here.
                const std::vector<char32_t> chars = decode_utf8(cluster);
                hb_codepoint_t own = 0;
                if (chars.size() == 1 && hb_font_get_nominal_glyph(font, chars[0], &own) &&
                    by_gid.count(own))
                    hint = "; the pack has its own glyph " + std::to_string(own) +
                           ", but the font's shaping substitutes this form here (noc bake "
                           "--closure TEXT bakes the forms a text shapes to; or turn the "
                           "feature off: --features -locl or -calt)";
                throw Error(ErrorKind::MissingGlyph,
                            "text: the pack of " + printable(pack.font_name) + " has no glyph " +
                                std::to_string(info[g].codepoint) + " for " +
                                describe_chars(cluster) + where + hint);
            }
            const PackGlyph& pg = pack.glyphs[it->second];
            // The texture square [0, S]^2 in texels is, in font units about the glyph origin,
            // [(0 - offset) / scale, (S - offset) / scale].
            double cx = (0.5 * S - pg.fit_offset_x) / pg.fit_scale;
            double cy = (0.5 * S - pg.fit_offset_y) / pg.fit_scale;
            GlyphInstance inst;
            inst.texture = it->second;
            inst.x = static_cast<float>(x + (ox + cx) * k);
            inst.y = static_cast<float>(baseline - (oy + cy) * k);
            inst.size = static_cast<float>(S / pg.fit_scale * k);
            if (const double em = glyph_em_texels(pack, it->second); em > 0)
                inst.em_texels = static_cast<float>(em);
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
        widest = std::max(widest, pen_x);
        line_start = line_end + 1;
    }
    out.advance = static_cast<float>(widest * k);
    return out;
}

} // namespace noc

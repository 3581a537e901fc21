#include "noc/font/glyph_set.hpp"

#include "noc/font/char_set.hpp"
#include "noc/font/harfbuzz_font.hpp"
#include "noc/runtime/errors.hpp"

#include <hb.h>

#include <algorithm>
#include <memory>
#include <set>

namespace noc {

namespace {

template <typename T, void (*F)(T*)> struct Deleter {
    void operator()(T* p) const { F(p); }
};

} // namespace

namespace {

struct Shaped {
    std::uint32_t glyph;
    std::uint32_t cluster; // byte offset of the glyph's first character in the text
};

std::vector<Shaped> shape(const FontFace& font, const std::string& utf8) {
    if (utf8.size() > (1u << 20))
        throw Error(ErrorKind::InvalidArgument, "--closure: text of more than 1 MiB");
    try {
        decode_utf8(utf8); // HarfBuzz would shape invalid bytes as U+FFFD
    } catch (const Error& e) {
        throw Error(ErrorKind::InvalidArgument, std::string("--closure: ") + e.what());
    }
    HarfBuzzFont hb(font.bytes(), font.path(), font.face_index());
    std::unique_ptr<hb_buffer_t, Deleter<hb_buffer_t, hb_buffer_destroy>> buf(hb_buffer_create());
    hb_buffer_add_utf8(buf.get(), utf8.data(), static_cast<int>(utf8.size()), 0, -1);
    hb_buffer_guess_segment_properties(buf.get());
    hb_shape(hb.get(), buf.get(), nullptr, 0);
    unsigned n = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.get(), &n);
    std::vector<Shaped> out;
    for (unsigned i = 0; i < n; ++i)
        out.push_back({info[i].codepoint, info[i].cluster});
    return out;
}

} // namespace

std::vector<std::uint32_t> shaped_glyphs(const FontFace& font, const std::string& utf8) {
    std::vector<std::uint32_t> out;
    std::set<std::uint32_t> seen;
    for (const Shaped& g : shape(font, utf8))
        if (seen.insert(g.glyph).second) out.push_back(g.glyph);
    return out;
}

GlyphSet select_glyphs(const FontFace& font, const GlyphSetSpec& spec) {
    GlyphSet set;
    std::set<std::uint32_t> seen;
    auto add = [&](std::uint32_t gid, char32_t cp) {
        if (seen.insert(gid).second) set.glyphs.push_back({gid, cp});
        if (set.glyphs.size() > kMaxBakeGlyphs)
            throw Error(ErrorKind::InvalidArgument, font.path() + ": more than " +
                                                        std::to_string(kMaxBakeGlyphs) +
                                                        " glyphs selected");
    };
    for (char32_t c : spec.chars) {
        if (!font.has_char(c)) {
            if (!spec.skip_missing)
                throw Error(ErrorKind::MissingGlyph,
                            font.path() + ": the font has no glyph for " + codepoint_label(c) +
                                " (--skip-missing leaves out the characters a font lacks)");
            set.skipped.push_back(c);
            continue;
        }
        add(font.glyph_index(c), c);
    }
    const long count = font.glyph_count();
    std::vector<char32_t> codepoints; // filled only when glyphs are chosen by index
    auto codepoint_of = [&](std::uint32_t gid) {
        if (codepoints.empty()) codepoints = font.glyph_codepoints();
        return gid < codepoints.size() ? codepoints[gid] : char32_t{0};
    };
    if (!spec.closure.empty())
        for (const Shaped& g : shape(font, spec.closure)) {
            if (g.glyph == 0) { // .notdef: the font lacks the character
                const char32_t c = decode_utf8(spec.closure.substr(g.cluster)).at(0);
                if (!spec.skip_missing)
                    throw Error(ErrorKind::MissingGlyph,
                                font.path() + ": the font has no glyph for " + codepoint_label(c) +
                                    " (in --closure; --skip-missing leaves out the characters "
                                    "a font lacks)");
                if (std::find(set.skipped.begin(), set.skipped.end(), c) == set.skipped.end())
                    set.skipped.push_back(c);
                continue;
            }
            add(g.glyph, codepoint_of(g.glyph));
        }
    for (std::uint32_t gid : spec.glyph_indices) {
        if (gid >= static_cast<std::uint64_t>(count))
            throw Error(ErrorKind::InvalidArgument,
                        font.path() + ": glyph index " + std::to_string(gid) +
                            " is out of range (the font has " + std::to_string(count) +
                            " glyphs, 0.." + std::to_string(count - 1) + ")");
        add(gid, codepoint_of(gid));
    }
    if (spec.all_glyphs) {
        if (count > static_cast<long>(kMaxBakeGlyphs))
            throw Error(ErrorKind::InvalidArgument,
                        font.path() + ": more than " + std::to_string(kMaxBakeGlyphs) + " glyphs");
        for (long g = 0; g < count; ++g)
            add(static_cast<std::uint32_t>(g), codepoint_of(static_cast<std::uint32_t>(g)));
    }
    if (set.glyphs.empty())
        throw Error(ErrorKind::InvalidArgument,
                    font.path() + ": no glyph to bake" +
                        (set.skipped.empty() ? "" : " (every character was missing)"));
    return set;
}

} // namespace noc

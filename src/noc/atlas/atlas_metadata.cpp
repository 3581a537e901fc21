#include "noc/atlas/atlas_metadata.hpp"

#include "noc/eval/json_writer.hpp"
#include "noc/font/char_set.hpp"
#include "noc/runtime/errors.hpp"

#include <cmath>
#include <cstdio>

namespace noc {

namespace {

void check_pages(const Atlas& a, const std::vector<std::string>& pages) {
    if (pages.size() != a.layout.pages.size())
        throw Error(ErrorKind::InvalidArgument, "atlas metadata: one file name per page");
}

long long px(double v) {
    return static_cast<long long>(std::lround(v));
}

// BMFont's integer pixel metrics of one glyph (y down from the line's top).
struct BmChar {
    long long x = 0, y = 0, w = 0, h = 0, xoffset = 0, yoffset = 0, xadvance = 0, page = 0;
};
long long bm_base(const Atlas& a) {
    return px(a.metrics.ascender * a.layout.scale());
}
BmChar bm_char(const Atlas& a, const AtlasGlyph& g) {
    BmChar c;
    c.xadvance = px(g.advance * a.layout.scale());
    if (!g.has_box()) return c;
    c.x = g.x, c.y = g.y, c.w = g.width, c.h = g.height, c.page = g.page;
    // The box's corners lie on whole pixels about the origin: exact integers.
    c.xoffset = g.left;
    c.yoffset = bm_base(a) - (g.bottom + g.height);
    return c;
}

std::string escape_quoted(const std::string& s) {
    std::string out;
    for (char ch : s)
        if (ch != '"' && static_cast<unsigned char>(ch) >= 0x20) out += ch;
    return out;
}

} // namespace

std::string msdf_atlas_json(const Atlas& a, YOrigin y_origin,
                            const std::vector<std::string>& pages) {
    check_pages(a, pages);
    const AtlasLayout& L = a.layout;
    const double em = a.metrics.units_per_em > 0 ? a.metrics.units_per_em : L.units_per_em;
    const bool up = y_origin == YOrigin::Bottom;
    const double yf = up ? 1.0 : -1.0;
    const bool several = L.pages.size() > 1;
    JsonWriter w;
    w.begin_object();
    w.key("atlas").begin_object();
    w.key("type").value(atlas_type_name(L.settings.type));
    w.key("distanceRange").value(L.settings.pxrange);
    w.key("distanceRangeMiddle").value(0.0);
    w.key("size").value(L.settings.size);
    w.key("width").value(static_cast<long long>(L.pages[0].width));
    w.key("height").value(static_cast<long long>(L.pages[0].height));
    w.key("yOrigin").value(up ? "bottom" : "top");
    // noc's addition: each glyph's origin (planeBounds' zero) lies on a pixel corner of its box.
    w.key("glyphOrigin").value("pixelCorner");
    if (several) w.key("pages").value(static_cast<long long>(L.pages.size()));
    w.end_object();
    if (!a.font_family.empty()) w.key("name").value(a.font_family);
    w.key("metrics").begin_object();
    w.key("emSize").value(1.0);
    w.key("lineHeight").value(a.metrics.line_height / em);
    w.key("ascender").value(yf * a.metrics.ascender / em);
    w.key("descender").value(yf * a.metrics.descender / em);
    w.key("underlineY").value(yf * a.metrics.underline_y / em);
    w.key("underlineThickness").value(a.metrics.underline_thickness / em);
    w.end_object();
    w.key("glyphs").begin_array();
    for (const AtlasGlyph& g : L.glyphs) {
        w.begin_object();
        if (g.codepoint)
            w.key("unicode").value(static_cast<long long>(g.codepoint));
        else
            w.key("index").value(static_cast<long long>(g.glyph_index));
        w.key("advance").value(g.advance / em);
        if (g.has_box()) {
            QuadBounds p = plane_bounds_em(L, g), q = atlas_bounds_px(L, g, up);
            // In msdf-atlas-gen's key order: the first y key is the one nearer the origin.
            auto bounds = [&](const char* name, double l, double b, double r, double t) {
                w.key(name).begin_object();
                if (up)
                    w.key("left")
                        .value(l)
                        .key("bottom")
                        .value(b)
                        .key("right")
                        .value(r)
                        .key("top")
                        .value(t);
                else
                    w.key("left")
                        .value(l)
                        .key("top")
                        .value(t)
                        .key("right")
                        .value(r)
                        .key("bottom")
                        .value(b);
                w.end_object();
            };
            bounds("planeBounds", p.left, yf * p.bottom, p.right, yf * p.top);
            bounds("atlasBounds", q.left, q.bottom, q.right, q.top);
            if (several) w.key("page").value(static_cast<long long>(g.page));
        }
        w.end_object();
    }
    w.end_array();
    w.key("kerning").begin_array();
    for (const KerningPair& k : a.kerning) {
        w.begin_object();
        w.key("unicode1").value(static_cast<long long>(k.first));
        w.key("unicode2").value(static_cast<long long>(k.second));
        w.key("advance").value(k.advance / em);
        w.end_object();
    }
    w.end_array();
    w.end_object();
    return w.str() + "\n";
}

std::string bmfont_text(const Atlas& a, const std::vector<std::string>& pages) {
    check_pages(a, pages);
    const AtlasLayout& L = a.layout;
    const double s = L.scale();
    const int p = L.settings.padding;
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line,
                  "info face=\"%s\" size=%lld bold=0 italic=0 charset=\"\" unicode=1 "
                  "stretchH=100 smooth=1 aa=1 padding=%d,%d,%d,%d spacing=0,0\n",
                  escape_quoted(a.font_family).c_str(), px(L.settings.size), p, p, p, p);
    out += line;
    std::snprintf(line, sizeof line,
                  "common lineHeight=%lld base=%lld scaleW=%d scaleH=%d pages=%zu packed=0 "
                  "alphaChnl=0 redChnl=0 greenChnl=0 blueChnl=0\n",
                  px(a.metrics.line_height * s), bm_base(a), L.pages[0].width, L.pages[0].height,
                  L.pages.size());
    out += line;
    for (std::size_t i = 0; i < pages.size(); ++i) {
        std::snprintf(line, sizeof line, "page id=%zu file=\"%s\"\n", i,
                      escape_quoted(pages[i]).c_str());
        out += line;
    }
    std::size_t n = 0;
    for (const AtlasGlyph& g : L.glyphs)
        n += g.codepoint != 0;
    std::snprintf(line, sizeof line, "chars count=%zu\n", n);
    out += line;
    for (const AtlasGlyph& g : L.glyphs) {
        if (!g.codepoint) continue; // BMFont names characters only
        BmChar c = bm_char(a, g);
        std::snprintf(line, sizeof line,
                      "char id=%u x=%lld y=%lld width=%lld height=%lld xoffset=%lld yoffset=%lld "
                      "xadvance=%lld page=%lld chnl=15\n",
                      g.codepoint, c.x, c.y, c.w, c.h, c.xoffset, c.yoffset, c.xadvance, c.page);
        out += line;
    }
    std::snprintf(line, sizeof line, "kernings count=%zu\n", a.kerning.size());
    out += line;
    for (const KerningPair& k : a.kerning) {
        std::snprintf(line, sizeof line, "kerning first=%u second=%u amount=%lld\n", k.first,
                      k.second, px(k.advance * s));
        out += line;
    }
    return out;
}

std::string bmfont_json(const Atlas& a, const std::vector<std::string>& pages) {
    check_pages(a, pages);
    const AtlasLayout& L = a.layout;
    const double s = L.scale();
    const long long p = L.settings.padding;
    JsonWriter w;
    w.begin_object();
    w.key("pages").begin_array();
    for (const std::string& f : pages)
        w.value(f);
    w.end_array();
    w.key("chars").begin_array();
    for (const AtlasGlyph& g : L.glyphs) {
        if (!g.codepoint) continue;
        BmChar c = bm_char(a, g);
        w.begin_object();
        w.key("id").value(static_cast<long long>(g.codepoint));
        w.key("index").value(static_cast<long long>(g.glyph_index));
        w.key("char").value(encode_utf8(g.codepoint));
        w.key("width").value(c.w).key("height").value(c.h);
        w.key("xoffset").value(c.xoffset).key("yoffset").value(c.yoffset);
        w.key("xadvance").value(c.xadvance);
        w.key("chnl").value(15LL);
        w.key("x").value(c.x).key("y").value(c.y);
        w.key("page").value(c.page);
        w.end_object();
    }
    w.end_array();
    w.key("info").begin_object();
    w.key("face").value(a.font_family);
    w.key("size").value(px(L.settings.size));
    w.key("bold").value(0LL).key("italic").value(0LL);
    w.key("charset").begin_array();
    for (const AtlasGlyph& g : L.glyphs)
        if (g.codepoint) w.value(encode_utf8(g.codepoint));
    w.end_array();
    w.key("unicode").value(1LL).key("stretchH").value(100LL);
    w.key("smooth").value(1LL).key("aa").value(1LL);
    w.key("padding").begin_array().value(p).value(p).value(p).value(p).end_array();
    w.key("spacing").begin_array().value(0LL).value(0LL).end_array();
    w.end_object();
    w.key("common").begin_object();
    w.key("lineHeight").value(px(a.metrics.line_height * s));
    w.key("base").value(bm_base(a));
    w.key("scaleW").value(static_cast<long long>(L.pages[0].width));
    w.key("scaleH").value(static_cast<long long>(L.pages[0].height));
    w.key("pages").value(static_cast<long long>(L.pages.size()));
    w.key("packed").value(0LL).key("alphaChnl").value(0LL).key("redChnl").value(0LL);
    w.key("greenChnl").value(0LL).key("blueChnl").value(0LL);
    w.end_object();
    w.key("distanceField").begin_object();
    w.key("fieldType").value(atlas_type_name(L.settings.type));
    w.key("distanceRange").value(L.settings.pxrange);
    w.end_object();
    w.key("kernings").begin_array();
    for (const KerningPair& k : a.kerning) {
        w.begin_object();
        w.key("first").value(static_cast<long long>(k.first));
        w.key("second").value(static_cast<long long>(k.second));
        w.key("amount").value(px(k.advance * s));
        w.end_object();
    }
    w.end_array();
    w.end_object();
    return w.str() + "\n";
}

} // namespace noc

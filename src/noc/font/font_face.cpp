#include "noc/font/font_face.hpp"

#include "noc/font/font_file.hpp"
#include "noc/font/freetype_face.hpp"
#include "noc/geometry/glyph_fit.hpp"
#include "noc/runtime/errors.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_FONT_FORMATS_H
#include FT_TRUETYPE_TABLES_H
#include FT_TRUETYPE_TAGS_H

#include <hb-ot.h>
#include <hb.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace noc {

namespace {

Vec2 vec(const FT_Vector& v) {
    return {static_cast<double>(v.x), static_cast<double>(v.y)};
}
Vec2 mid(Vec2 a, Vec2 b) {
    return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
}

// Walks one contour's points and tags as FT_Outline_Decompose does, in double precision.
// Returns false on an invalid tag sequence.
bool walk_contour(const FT_Outline& o, int first, int last, Contour& out) {
    const FT_Vector* pts = o.points;
    const char* tags = o.tags;
    auto tag = [&](int i) { return FT_CURVE_TAG(static_cast<unsigned char>(tags[i])); };
    Vec2 v_start = vec(pts[first]);
    int point = first;
    int limit = last;
    if (tag(first) == FT_CURVE_TAG_CUBIC) return false;
    if (tag(first) == FT_CURVE_TAG_CONIC) {
        if (tag(last) == FT_CURVE_TAG_ON) {
            v_start = vec(pts[last]);
            --limit;
        } else {
            v_start = mid(v_start, vec(pts[last])); // implied on-curve point, not rounded
        }
        --point; // the first point is then read as a control point
    }
    Vec2 cur = v_start;
    while (point < limit) {
        ++point;
        int t = tag(point);
        if (t == FT_CURVE_TAG_ON) {
            Vec2 p = vec(pts[point]);
            out.segments.push_back(make_line(cur, p));
            cur = p;
            continue;
        }
        if (t == FT_CURVE_TAG_CONIC) {
            Vec2 control = vec(pts[point]);
            bool closed = true;
            while (point < limit) {
                ++point;
                Vec2 p = vec(pts[point]);
                int t2 = tag(point);
                if (t2 == FT_CURVE_TAG_ON) {
                    out.segments.push_back(make_quadratic(cur, control, p));
                    cur = p;
                    closed = false;
                    break;
                }
                if (t2 != FT_CURVE_TAG_CONIC) return false;
                Vec2 m = mid(control, p);
                out.segments.push_back(make_quadratic(cur, control, m));
                cur = m;
                control = p;
            }
            if (closed) {
                out.segments.push_back(make_quadratic(cur, control, v_start));
                return true;
            }
            continue;
        }
        // Cubic: two off-curve points, then an on-curve point or the contour's start.
        if (point + 1 > limit || tag(point + 1) != FT_CURVE_TAG_CUBIC) return false;
        Vec2 c1 = vec(pts[point]), c2 = vec(pts[point + 1]);
        point += 2;
        if (point <= limit) {
            Vec2 p = vec(pts[point]);
            out.segments.push_back(make_cubic(cur, c1, c2, p));
            cur = p;
            continue;
        }
        out.segments.push_back(make_cubic(cur, c1, c2, v_start));
        return true;
    }
    if (cur.x != v_start.x || cur.y != v_start.y) out.segments.push_back(make_line(cur, v_start));
    return true;
}

// --- CFF and CFF2 outlines through HarfBuzz ---------------------------------------------------
// FreeType's CFF engine hands unhinted outlines over in whole font units (it truncates the
// charstrings' 16.16 coordinates), so 590.999 arrives as 590. HarfBuzz draws the same
// charstrings in float: these outlines are drawn there, from the tables FreeType read.

// The face's tables as FreeType holds them (the same bytes, collections and WOFF included).
hb_blob_t* reference_sfnt_table(hb_face_t*, hb_tag_t tag, void* user_data) {
    FT_Face face = static_cast<FT_Face>(user_data);
    FT_ULong length = 0;
    if (FT_Load_Sfnt_Table(face, tag, 0, nullptr, &length) || length == 0 || length > UINT_MAX)
        return nullptr;
    auto* buffer = static_cast<FT_Byte*>(std::malloc(length));
    if (!buffer) return nullptr;
    if (FT_Load_Sfnt_Table(face, tag, 0, buffer, &length)) {
        std::free(buffer);
        return nullptr;
    }
    return hb_blob_create(reinterpret_cast<const char*>(buffer), static_cast<unsigned>(length),
                          HB_MEMORY_MODE_WRITABLE, buffer, std::free);
}

bool has_sfnt_table(FT_Face face, FT_ULong tag) {
    FT_ULong length = 0;
    return FT_Load_Sfnt_Table(face, tag, 0, nullptr, &length) == 0 && length > 0;
}

// Collects HarfBuzz's drawing as contours in the shape of walk_contour's: each contour closed
// by its last segment, lines of zero length left out (FreeType's CFF engine drops them too),
// curves kept as they are. Stops recording past `max_segments` (failed).
struct HarfBuzzPen {
    std::vector<Contour> contours;
    Contour contour;
    Vec2 start, cur;
    std::size_t segments = 0;
    std::size_t max_segments = 0;
    bool failed = false;

    void add(const Segment& s) noexcept {
        if (failed) return;
        if (++segments > max_segments) {
            failed = true;
            return;
        }
        try {
            contour.segments.push_back(s);
        } catch (...) {
            failed = true;
        }
    }
    void finish_contour() noexcept {
        if (!failed && !contour.segments.empty()) {
            // HarfBuzz closes each path with a line itself; this only keeps the shape closed.
            if (cur.x != start.x || cur.y != start.y) add(make_line(cur, start));
            try {
                contours.push_back(std::move(contour));
            } catch (...) {
                failed = true;
            }
        }
        contour.segments.clear();
        cur = start;
    }
};

HarfBuzzPen& pen_of(void* draw_data) {
    return *static_cast<HarfBuzzPen*>(draw_data);
}
Vec2 vec(float x, float y) {
    return {static_cast<double>(x), static_cast<double>(y)};
}
void hb_move_to(hb_draw_funcs_t*, void* data, hb_draw_state_t*, float x, float y, void*) {
    HarfBuzzPen& pen = pen_of(data);
    pen.finish_contour();
    pen.start = pen.cur = vec(x, y);
}
void hb_line_to(hb_draw_funcs_t*, void* data, hb_draw_state_t*, float x, float y, void*) {
    HarfBuzzPen& pen = pen_of(data);
    Vec2 p = vec(x, y);
    if (p.x == pen.cur.x && p.y == pen.cur.y) return; // zero length
    pen.add(make_line(pen.cur, p));
    pen.cur = p;
}
void hb_quadratic_to(hb_draw_funcs_t*, void* data, hb_draw_state_t*, float cx, float cy, float x,
                     float y, void*) {
    HarfBuzzPen& pen = pen_of(data);
    Vec2 p = vec(x, y);
    pen.add(make_quadratic(pen.cur, vec(cx, cy), p));
    pen.cur = p;
}
void hb_cubic_to(hb_draw_funcs_t*, void* data, hb_draw_state_t*, float c1x, float c1y, float c2x,
                 float c2y, float x, float y, void*) {
    HarfBuzzPen& pen = pen_of(data);
    Vec2 p = vec(x, y);
    pen.add(make_cubic(pen.cur, vec(c1x, c1y), vec(c2x, c2y), p));
    pen.cur = p;
}
void hb_close_path(hb_draw_funcs_t*, void* data, hb_draw_state_t*, void*) {
    pen_of(data).finish_contour();
}

// FreeType's points are HarfBuzz's cut to whole font units: within one unit (and float's
// rounding of large coordinates) of each other.
bool within_a_unit(double exact, double whole) {
    double tol = 1.0 / 64 + 1e-6 * std::fabs(whole);
    return std::fabs(exact - whole) <= 1.0 + tol;
}
bool same_segment(const Segment& exact, const Segment& whole) {
    if (exact.kind != whole.kind) return false;
    for (int i = 0; i <= exact.degree(); ++i)
        if (!within_a_unit(exact.p[i].x, whole.p[i].x) ||
            !within_a_unit(exact.p[i].y, whole.p[i].y))
            return false;
    return true;
}
// A line no longer than a unit each way: one side may lack it (a closing line of less than a
// unit, which FreeType's whole units make zero; a zero-length line FreeType kept).
bool short_line(const Segment& s) {
    return s.kind == SegmentKind::Line && within_a_unit(s.p[0].x, s.p[1].x) &&
           within_a_unit(s.p[0].y, s.p[1].y);
}
// Whether HarfBuzz drew the glyph FreeType loaded: the same contours, segment for segment,
// apart from lines under a unit long, each point within a unit. Guards against the two
// engines reading a damaged or unusual font differently (a FontMatrix FreeType applies, a
// charstring HarfBuzz gives up on part way): then FreeType's outline is kept.
bool same_outline(const std::vector<Contour>& exact, const std::vector<Contour>& whole) {
    if (exact.size() != whole.size()) return false;
    for (std::size_t c = 0; c < exact.size(); ++c) {
        const std::vector<Segment>& a = exact[c].segments;
        const std::vector<Segment>& b = whole[c].segments;
        std::size_t i = 0, j = 0;
        while (i < a.size() && j < b.size()) {
            if (same_segment(a[i], b[j])) {
                ++i;
                ++j;
            } else if (short_line(a[i])) {
                ++i;
            } else if (short_line(b[j])) {
                ++j;
            } else {
                return false;
            }
        }
        for (; i < a.size(); ++i)
            if (!short_line(a[i])) return false;
        for (; j < b.size(); ++j)
            if (!short_line(b[j])) return false;
    }
    return true;
}

} // namespace

std::string codepoint_label(char32_t cp) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(cp));
    return buf;
}

struct FontFace::Impl {
    FT_Library lib = nullptr;
    FT_Face face = nullptr;
    std::string path;
    int index = 0;
    std::vector<std::uint8_t> bytes; // the font's bytes (FreeType reads them in place)
    // CFF and CFF2 faces only: HarfBuzz over FreeType's tables, drawing in font units.
    hb_face_t* hb_face = nullptr;
    hb_font_t* hb_font = nullptr;
    hb_draw_funcs_t* hb_draw = nullptr;
    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl() {
        if (hb_draw) hb_draw_funcs_destroy(hb_draw);
        if (hb_font) hb_font_destroy(hb_font);
        if (hb_face) hb_face_destroy(hb_face); // before FT_Done_Face: it reads through `face`
        if (face) FT_Done_Face(face);
        if (lib) FT_Done_FreeType(lib);
    }
    std::string where(std::uint32_t gid, char32_t cp) const {
        std::string s = path + ": glyph " + std::to_string(gid);
        if (cp) s += " (" + codepoint_label(cp) + ")";
        return s;
    }
    void load(std::uint32_t gid, char32_t cp) const {
        if (gid >= static_cast<std::uint32_t>(face->num_glyphs))
            throw Error(ErrorKind::MissingGlyph, where(gid, cp) + ": glyph index out of range (" +
                                                     std::to_string(face->num_glyphs) + " glyphs)");
        FT_Error e = FT_Load_Glyph(face, gid, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING);
        if (e)
            throw Error(ErrorKind::FontData,
                        where(gid, cp) + ": cannot load: " + freetype_error(e));
        if (face->glyph->format != FT_GLYPH_FORMAT_OUTLINE)
            throw Error(ErrorKind::FontData,
                        where(gid, cp) + ": has no vector outline (bitmap-only font?)");
    }

    // An OpenType font whose outlines are CFF or CFF2 charstrings (one of the two tables, no
    // 'glyf') gets HarfBuzz for its outlines; any other keeps FreeType's alone.
    void attach_harfbuzz() {
        if (!FT_IS_SFNT(face)) return; // a bare CFF or Type 1 file: HarfBuzz reads only sfnt
        const char* format = FT_Get_Font_Format(face);
        if (!format || std::strcmp(format, "CFF") != 0) return;
        bool cff = has_sfnt_table(face, TTAG_CFF), cff2 = has_sfnt_table(face, TTAG_CFF2);
        if (cff == cff2 || has_sfnt_table(face, TTAG_glyf)) return;
        hb_face = hb_face_create_for_tables(reference_sfnt_table, face, nullptr);
        hb_font = hb_font_create(hb_face);
        hb_ot_font_set_funcs(hb_font);
        int upem = static_cast<int>(hb_face_get_upem(hb_face));
        hb_font_set_scale(hb_font, upem, upem); // one unit per font unit
        hb_draw = hb_draw_funcs_create();
        hb_draw_funcs_set_move_to_func(hb_draw, hb_move_to, nullptr, nullptr);
        hb_draw_funcs_set_line_to_func(hb_draw, hb_line_to, nullptr, nullptr);
        hb_draw_funcs_set_quadratic_to_func(hb_draw, hb_quadratic_to, nullptr, nullptr);
        hb_draw_funcs_set_cubic_to_func(hb_draw, hb_cubic_to, nullptr, nullptr);
        hb_draw_funcs_set_close_path_func(hb_draw, hb_close_path, nullptr, nullptr);
        hb_draw_funcs_make_immutable(hb_draw);
    }

    // HarfBuzz's contours for the glyph FreeType loaded as `whole`, if they agree with them
    // (same_outline); false otherwise. Never more segments than FreeType's plus one closing
    // line per contour, so FreeType's limits on points and contours hold here too.
    bool draw_with_harfbuzz(std::uint32_t gid, const Shape& whole,
                            std::vector<Contour>& out) const {
        HarfBuzzPen pen;
        pen.max_segments = whole.segment_count() + whole.contours.size();
#if HB_VERSION_ATLEAST(7, 0, 0)
        hb_font_draw_glyph(hb_font, gid, hb_draw, &pen);
#else
        hb_font_get_glyph_shape(hb_font, gid, hb_draw, &pen);
#endif
        pen.finish_contour();
        if (pen.failed || !same_outline(pen.contours, whole.contours)) return false;
        out = std::move(pen.contours);
        return true;
    }

    GlyphOutline outline(std::uint32_t gid, char32_t cp, bool exact_cff) const;
};

FontFace::FontFace(const std::string& path, int face_index)
    : FontFace(read_font_file(path), path, face_index) {}

FontFace::FontFace(std::vector<std::uint8_t> bytes, const std::string& label, int face_index)
    : impl_(std::make_unique<Impl>()) {
    if (bytes.empty()) throw Error(ErrorKind::NotAFont, label + ": no font data (0 bytes)");
    impl_->bytes = std::move(bytes);
    open(label, face_index);
}

void FontFace::open(const std::string& label, int face_index) {
    impl_->path = label;
    impl_->index = face_index;
    FT_Error e = FT_Init_FreeType(&impl_->lib);
    if (e) throw Error(ErrorKind::FontData, "cannot initialise FreeType: " + freetype_error(e));
    impl_->face = open_freetype_face(impl_->lib, impl_->bytes, label, face_index);
    impl_->attach_harfbuzz();
}

FontFace::~FontFace() = default;
FontFace::FontFace(FontFace&&) noexcept = default;
FontFace& FontFace::operator=(FontFace&&) noexcept = default;

const std::string& FontFace::path() const {
    return impl_->path;
}
std::string FontFace::stem() const {
    return std::filesystem::path(impl_->path).stem().string();
}
std::string FontFace::family() const {
    return impl_->face->family_name ? impl_->face->family_name : "";
}
std::string FontFace::style() const {
    return impl_->face->style_name ? impl_->face->style_name : "";
}
int FontFace::face_index() const {
    return impl_->index;
}
int FontFace::face_count() const {
    return static_cast<int>(impl_->face->num_faces);
}
std::string FontFace::postscript_name() const {
    const char* name = FT_Get_Postscript_Name(impl_->face);
    return name ? name : "";
}
int FontFace::units_per_em() const {
    return impl_->face->units_per_EM;
}
FaceLineMetrics FontFace::line_metrics() const {
    const FT_Face f = impl_->face;
    FaceLineMetrics m;
    m.ascender = f->ascender;
    m.descender = f->descender;
    m.line_height = f->height;
    m.line_gap = m.line_height - (m.ascender - m.descender);
    m.underline_position = f->underline_position;
    m.underline_thickness = f->underline_thickness;
    return m;
}
const std::vector<std::uint8_t>& FontFace::bytes() const {
    return impl_->bytes;
}
std::vector<char32_t> FontFace::glyph_codepoints() const {
    std::vector<char32_t> out(
        static_cast<std::size_t>(std::max<FT_Long>(impl_->face->num_glyphs, 0)), 0);
    if (!impl_->face->charmap || impl_->face->charmap->encoding != FT_ENCODING_UNICODE) return out;
    FT_UInt gid = 0;
    for (FT_ULong c = FT_Get_First_Char(impl_->face, &gid); gid != 0;
         c = FT_Get_Next_Char(impl_->face, c, &gid))
        if (gid < out.size() && (out[gid] == 0 || c < out[gid]))
            out[gid] = static_cast<char32_t>(c);
    return out;
}
long FontFace::glyph_count() const {
    return impl_->face->num_glyphs;
}
bool FontFace::is_cff() const {
    const char* fmt = FT_Get_Font_Format(impl_->face);
    return fmt && (std::string(fmt) == "CFF" || std::string(fmt) == "Type 1" ||
                   std::string(fmt) == "CID Type 1");
}

bool FontFace::has_char(char32_t cp) const {
    return FT_Get_Char_Index(impl_->face, cp) != 0;
}

std::uint32_t FontFace::glyph_index(char32_t cp) const {
    FT_UInt g = FT_Get_Char_Index(impl_->face, cp);
    if (g == 0)
        throw Error(ErrorKind::MissingGlyph,
                    impl_->path + ": the font has no glyph for " + codepoint_label(cp));
    return g;
}

GlyphOutline FontFace::load_char(char32_t cp) const {
    return load_glyph(glyph_index(cp), cp);
}

GlyphOutline FontFace::load_glyph(std::uint32_t gid, char32_t cp) const {
    return impl_->outline(gid, cp, true);
}

GlyphOutline FontFace::load_glyph_with_freetype(std::uint32_t gid, char32_t cp) const {
    return impl_->outline(gid, cp, false);
}

GlyphOutline FontFace::Impl::outline(std::uint32_t gid, char32_t cp, bool exact_cff) const {
    load(gid, cp);
    FT_GlyphSlot slot = face->glyph;
    const FT_Outline& o = slot->outline;
    GlyphOutline g;
    g.codepoint = cp;
    g.glyph_index = gid;
    g.shape.fill_rule =
        (o.flags & FT_OUTLINE_EVEN_ODD_FILL) ? FillRule::EvenOdd : FillRule::NonZero;
    int first = 0;
    for (int c = 0; c < o.n_contours; ++c) {
        int last = o.contours[c];
        if (last < first || last >= o.n_points)
            throw Error(ErrorKind::FontData, where(gid, cp) + ": corrupt contour table");
        Contour contour;
        if (!walk_contour(o, first, last, contour))
            throw Error(ErrorKind::FontData,
                        where(gid, cp) + ": invalid point tags in contour " + std::to_string(c));
        if (!contour.segments.empty()) g.shape.contours.push_back(std::move(contour));
        first = last + 1;
    }
    // CFF: the same outline at the charstrings' own precision (FreeType's, cut to whole units,
    // stays where HarfBuzz disagrees with it). Metrics stay FreeType's.
    if (exact_cff && hb_font) {
        std::vector<Contour> exact;
        if (draw_with_harfbuzz(gid, g.shape, exact)) g.shape.contours = std::move(exact);
    }
    g.bounds = exact_bounds(g.shape);
    g.metrics.advance = static_cast<double>(slot->metrics.horiAdvance);
    g.metrics.bearing_x = static_cast<double>(slot->metrics.horiBearingX);
    g.metrics.bearing_y = static_cast<double>(slot->metrics.horiBearingY);
    g.metrics.width = static_cast<double>(slot->metrics.width);
    g.metrics.height = static_cast<double>(slot->metrics.height);
    return g;
}

std::vector<std::uint8_t> FontFace::rasterize_with_freetype(std::uint32_t gid, const GlyphFit& fit,
                                                            int pixels) const {
    if (pixels < 1 || pixels > 16384)
        throw Error(ErrorKind::InvalidArgument, "rasterize: pixel size out of range");
    impl_->load(gid, 0);
    FT_Outline copy;
    const FT_Outline& src = impl_->face->glyph->outline;
    FT_Error e =
        FT_Outline_New(impl_->lib, static_cast<FT_UInt>(src.n_points), src.n_contours, &copy);
    if (e) throw Error(ErrorKind::FontData, "FT_Outline_New: " + freetype_error(e));
    FT_Outline_Copy(&src, &copy);
    double px = double(pixels) / fit.size;
    for (int i = 0; i < copy.n_points; ++i) {
        Vec2 t = fit.to_texel(vec(src.points[i]));
        copy.points[i].x = static_cast<FT_Pos>(std::lround(t.x * px * 64.0));
        copy.points[i].y = static_cast<FT_Pos>(std::lround(t.y * px * 64.0));
    }
    std::vector<std::uint8_t> out(static_cast<std::size_t>(pixels) * pixels, 0);
    FT_Bitmap bmp{};
    bmp.rows = static_cast<unsigned>(pixels);
    bmp.width = static_cast<unsigned>(pixels);
    bmp.pitch = pixels;
    bmp.buffer = out.data();
    bmp.num_grays = 256;
    bmp.pixel_mode = FT_PIXEL_MODE_GRAY;
    e = FT_Outline_Get_Bitmap(impl_->lib, &copy, &bmp);
    FT_Outline_Done(impl_->lib, &copy);
    if (e) throw Error(ErrorKind::FontData, "FT_Outline_Get_Bitmap: " + freetype_error(e));
    return out;
}

} // namespace noc

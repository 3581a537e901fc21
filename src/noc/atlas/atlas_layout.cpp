#include "noc/atlas/atlas_layout.hpp"

#include "noc/atlas/rect_packing.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace noc {

namespace {

[[noreturn]] void bad(const std::string& what) {
    throw Error(ErrorKind::InvalidArgument, "atlas: " + what);
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// Packs the boxes of `todo` (indices into glyphs) into one page of side×side; returns the
// indices left over.
std::vector<std::size_t> fill_page(std::vector<AtlasGlyph>& glyphs,
                                   const std::vector<std::size_t>& todo, int side, int page,
                                   bool* all) {
    std::vector<PackRect> rects(todo.size());
    for (std::size_t i = 0; i < todo.size(); ++i) {
        rects[i].w = glyphs[todo[i]].width;
        rects[i].h = glyphs[todo[i]].height;
    }
    *all = pack_rects(rects, side, side);
    std::vector<std::size_t> rest;
    for (std::size_t i = 0; i < todo.size(); ++i) {
        AtlasGlyph& g = glyphs[todo[i]];
        if (rects[i].packed) {
            g.page = page;
            g.x = rects[i].x;
            g.y = rects[i].y;
        } else {
            rest.push_back(todo[i]);
        }
    }
    return rest;
}

} // namespace

const char* atlas_type_name(AtlasType type) {
    switch (type) {
    case AtlasType::Sdf:
        return "sdf";
    case AtlasType::Psdf:
        return "psdf";
    case AtlasType::Msdf:
        return "msdf";
    case AtlasType::Mtsdf:
        return "mtsdf";
    }
    return "sdf";
}

AtlasType parse_atlas_type(const std::string& name) {
    for (AtlasType t : {AtlasType::Sdf, AtlasType::Psdf, AtlasType::Msdf, AtlasType::Mtsdf})
        if (name == atlas_type_name(t)) return t;
    bad("type '" + name + "' is not one of sdf, psdf, msdf, mtsdf");
}

int atlas_channels(AtlasType type) {
    return type == AtlasType::Msdf ? 3 : type == AtlasType::Mtsdf ? 4 : 1;
}

void check_atlas_settings(const AtlasSettings& s) {
    const int channels = atlas_channels(s.type); // an out-of-range enum is refused here
    if (channels == 1 && s.type != AtlasType::Sdf && s.type != AtlasType::Psdf)
        bad("unknown atlas type");
    if (!(s.size >= kMinAtlasSize && s.size <= kMaxAtlasSize))
        bad("size " + num(s.size) + " px/em is outside " + num(kMinAtlasSize) + ".." +
            num(kMaxAtlasSize));
    if (!(s.pxrange >= kMinPxRange && s.pxrange <= kMaxPxRange))
        bad("pxrange " + num(s.pxrange) + " is outside " + num(kMinPxRange) + ".." +
            num(kMaxPxRange));
    if (s.padding < 0 || s.padding > kMaxPadding)
        bad("padding " + std::to_string(s.padding) + " is outside 0.." +
            std::to_string(kMaxPadding));
    if (s.max_page < kMinPageSide || s.max_page > kMaxPageSide)
        bad("page size " + std::to_string(s.max_page) + " is outside " +
            std::to_string(kMinPageSide) + ".." + std::to_string(kMaxPageSide));
}

AtlasLayout layout_atlas(std::vector<AtlasGlyph> glyphs, double units_per_em,
                         const AtlasSettings& settings) {
    check_atlas_settings(settings);
    if (!(units_per_em >= 16 && units_per_em <= 16384))
        bad("units per em " + num(units_per_em) + " out of range");
    AtlasLayout out;
    out.settings = settings;
    out.units_per_em = units_per_em;
    const double s = settings.size / units_per_em;
    // Half the range and the padding around the ink, plus half a pixel so that the quad
    // (through the edge pixels' centres) still holds all of it.
    const double grow = 0.5 * settings.pxrange + settings.padding + 0.5;
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < glyphs.size(); ++i) {
        AtlasGlyph& g = glyphs[i];
        g.page = -1;
        g.left = g.bottom = g.width = g.height = 0;
        if (!g.bounds.valid || !(g.bounds.width() >= 0 && g.bounds.height() >= 0)) continue;
        double l = std::floor(s * g.bounds.x0 - grow), r = std::ceil(s * g.bounds.x1 + grow);
        double b = std::floor(s * g.bounds.y0 - grow), t = std::ceil(s * g.bounds.y1 + grow);
        if (!(r - l <= settings.max_page && t - b <= settings.max_page))
            bad("glyph " + std::to_string(g.glyph_index) + " needs a box of " + num(r - l) + "x" +
                num(t - b) + " pixels, larger than a page (" + std::to_string(settings.max_page) +
                "); lower --size or raise --max-page");
        g.left = static_cast<int>(l);
        g.bottom = static_cast<int>(b);
        g.width = static_cast<int>(r - l);
        g.height = static_cast<int>(t - b);
        todo.push_back(i);
    }
    // Taller boxes first packs tighter with a skyline; ties by index keep it deterministic.
    std::stable_sort(todo.begin(), todo.end(), [&](std::size_t a, std::size_t b) {
        return glyphs[a].height > glyphs[b].height;
    });
    if (todo.empty()) {
        out.pages.push_back({kMinPageSide / 4, kMinPageSide / 4});
    } else {
        double area = 0;
        for (std::size_t i : todo)
            area += double(glyphs[i].width) * glyphs[i].height;
        // The smallest square power of two that holds everything, if any up to max_page does.
        int side = 16;
        while (side < settings.max_page && double(side) * side < area)
            side *= 2;
        side = std::min(side, settings.max_page);
        for (;; side = std::min(side * 2, settings.max_page)) {
            bool all = false;
            fill_page(glyphs, todo, side, 0, &all);
            if (all) {
                // Cut to what the boxes use: a tight page, not always a square.
                AtlasPage page{0, 0};
                for (std::size_t i : todo) {
                    page.width = std::max(page.width, glyphs[i].x + glyphs[i].width);
                    page.height = std::max(page.height, glyphs[i].y + glyphs[i].height);
                }
                out.pages.push_back(page);
                todo.clear();
                break;
            }
            if (side == settings.max_page) break;
        }
        // Several pages of max_page², each filled with what is left.
        while (!todo.empty()) {
            int page = static_cast<int>(out.pages.size());
            if (page >= kMaxAtlasPages)
                bad("the glyphs need more than " + std::to_string(kMaxAtlasPages) +
                    " pages; lower --size or raise --max-page");
            bool all = false;
            std::vector<std::size_t> rest = fill_page(glyphs, todo, settings.max_page, page, &all);
            if (rest.size() == todo.size()) bad("a glyph box does not fit an empty page");
            out.pages.push_back({settings.max_page, settings.max_page});
            todo = std::move(rest);
        }
    }
    double pixels = 0;
    for (const AtlasPage& p : out.pages)
        pixels += double(p.width) * p.height * atlas_channels(settings.type);
    if (pixels > kMaxAtlasPixels)
        bad("the pages would hold " + num(pixels) + " channel values, more than " +
            num(kMaxAtlasPixels) + "; lower --size or use fewer glyphs");
    out.glyphs = std::move(glyphs);
    return out;
}

Vec2 atlas_pixel_centre(const AtlasLayout& layout, const AtlasGlyph& g, int col, int row) {
    const double s = layout.scale();
    return {(g.left + col + 0.5) / s, (g.bottom + (g.height - 1 - row) + 0.5) / s};
}

double encode_atlas_distance(double d_pixels, double pxrange) {
    return std::clamp(0.5 + d_pixels / pxrange, 0.0, 1.0);
}

QuadBounds plane_bounds_em(const AtlasLayout& layout, const AtlasGlyph& g) {
    if (!g.has_box()) return {};
    const double e = layout.settings.size; // pixels per em
    return {(g.left + 0.5) / e, (g.bottom + 0.5) / e, (g.left + g.width - 0.5) / e,
            (g.bottom + g.height - 0.5) / e};
}

QuadBounds atlas_bounds_px(const AtlasLayout& layout, const AtlasGlyph& g, bool y_up) {
    if (!g.has_box()) return {};
    const double H = layout.pages.at(static_cast<std::size_t>(g.page)).height;
    QuadBounds q;
    q.left = g.x + 0.5;
    q.right = g.x + g.width - 0.5;
    if (y_up) {
        q.bottom = H - (g.y + g.height) + 0.5;
        q.top = H - g.y - 0.5;
    } else {
        q.top = g.y + 0.5;
        q.bottom = g.y + g.height - 0.5;
    }
    return q;
}

} // namespace noc

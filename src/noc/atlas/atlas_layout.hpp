#pragma once
// The geometry of a glyph atlas (docs/design.md, "Atlas"): one em-uniform scale for every glyph
// (`size` atlas pixels per em, msdf-atlas-gen's meaning), each glyph's box of whole pixels
// around its ink bounds widened by half the distance range and the padding, with the glyph
// origin on a pixel corner, and the boxes packed into pages (stb_rect_pack).
#include "noc/export/noc_atlas_export.h"
#include "noc/geometry/shape.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

// msdf-atlas-gen's atlas types (its names, JSON `atlas.type`; docs/design.md, "Atlas types"):
// sdf the true signed distance (one channel); psdf the signed pseudo-distance (one channel, the
// nearest edge extended along its tangents); msdf three channels of pseudo-distance to edges
// coloured so that every corner separates two channels (edge_colouring.hpp), the median
// reconstructing sharp corners; mtsdf msdf plus the true signed distance as alpha.
enum class AtlasType { Sdf, Psdf, Msdf, Mtsdf };
NOC_ATLAS_EXPORT const char* atlas_type_name(AtlasType type);
// InvalidArgument naming the value unless it is one of the names above.
NOC_ATLAS_EXPORT AtlasType parse_atlas_type(const std::string& name);
// 1, 1, 3, 4: the channels of each pixel, interleaved in AtlasImages and in the page files.
NOC_ATLAS_EXPORT int atlas_channels(AtlasType type);

struct NOC_ATLAS_EXPORT AtlasSettings {
    AtlasType type = AtlasType::Sdf;
    double size = 32;    // atlas pixels per em
    double pxrange = 4;  // distance range in atlas pixels: values 0..1 span ±pxrange/2
    int padding = 0;     // extra pixels around each box beyond the range
    int max_page = 2048; // largest page side in pixels; more pages when one is full
};

// Bounds on untrusted settings (InvalidArgument naming the setting).
constexpr double kMinAtlasSize = 4, kMaxAtlasSize = 1024;
constexpr double kMinPxRange = 0.5, kMaxPxRange = 64;
constexpr int kMaxPadding = 64;
constexpr int kMinPageSide = 64, kMaxPageSide = 8192;
constexpr int kMaxAtlasPages = 64;
// All pages together, pixels times channels (the field is held as floats while it is made:
// 256 MiB).
constexpr double kMaxAtlasPixels = double(1 << 26);
NOC_ATLAS_EXPORT void check_atlas_settings(const AtlasSettings& settings);

struct NOC_ATLAS_EXPORT AtlasGlyph {
    std::uint32_t codepoint = 0; // 0: none
    std::uint32_t glyph_index = 0;
    double advance = 0; // font units
    Bounds bounds;      // ink, font units, y up (invalid: a blank glyph, no box)
    // The box: whole pixels at `size` pixels per em; its lower-left corner lies (left, bottom)
    // pixels from the glyph origin (y up). width 0: no box.
    int left = 0, bottom = 0, width = 0, height = 0;
    // Where the box sits: page, and its top-left pixel (x right, y down from the page's top).
    int page = -1, x = 0, y = 0;
    bool has_box() const { return width > 0 && height > 0; }
};

struct NOC_ATLAS_EXPORT AtlasPage {
    int width = 0, height = 0;
};

struct NOC_ATLAS_EXPORT AtlasLayout {
    AtlasSettings settings;
    double units_per_em = 0;
    std::vector<AtlasGlyph> glyphs;
    std::vector<AtlasPage> pages;
    double scale() const { return settings.size / units_per_em; } // pixels per font unit
};

// Sizes each glyph's box from its bounds (throws InvalidArgument when one is larger than a
// page) and packs the boxes: into the smallest square power-of-two page that holds them all,
// cut to the boxes' extent, else into
// pages of max_page² filled one after another (throws past kMaxAtlasPages or kMaxAtlasPixels,
// before any field is made).
NOC_ATLAS_EXPORT AtlasLayout layout_atlas(std::vector<AtlasGlyph> glyphs, double units_per_em,
                                          const AtlasSettings& settings);

// The centre of box pixel (col, row from the box's top) in font units about the glyph origin.
NOC_ATLAS_EXPORT Vec2 atlas_pixel_centre(const AtlasLayout& layout, const AtlasGlyph& g, int col,
                                         int row);

// msdf-atlas-gen's single-channel `sdf` encoding: 0.5 + d / pxrange, clamped to [0, 1]; d in
// atlas pixels, positive inside.
NOC_ATLAS_EXPORT double encode_atlas_distance(double d_pixels, double pxrange);

// Quad bounds as msdf-atlas-gen writes them: plane bounds in em about the glyph origin (y up),
// atlas bounds in pixels of the page, both through the centres of the box's edge pixels.
struct NOC_ATLAS_EXPORT QuadBounds {
    double left = 0, bottom = 0, right = 0, top = 0;
};
NOC_ATLAS_EXPORT QuadBounds plane_bounds_em(const AtlasLayout& layout, const AtlasGlyph& g);
// y_up: atlas y measured up from the page's bottom (yOrigin bottom); else down from its top.
NOC_ATLAS_EXPORT QuadBounds atlas_bounds_px(const AtlasLayout& layout, const AtlasGlyph& g,
                                            bool y_up);

} // namespace noc

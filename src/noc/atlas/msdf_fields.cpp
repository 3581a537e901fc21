#include "noc/atlas/msdf_fields.hpp"

#include "noc/geometry/edge_colouring.hpp"
#include "noc/geometry/glyph_fit.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/geometry/visible_outline.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/msdf_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace noc {

namespace {

// msdfgen's edge threshold: a channel may change by at most 1.001 pixels of distance per pixel.
constexpr double kClashPixels = 1.001;
// Ends of visible pieces closer than this (atlas pixels) are one point of the outline: pieces
// cut where contours cross end within about 1e-8 pixels of each other.
constexpr double kChainTolerance = 1e-6;

void check(const AtlasLayout& layout, const std::vector<ColouredBoxShape>& shapes) {
    if (shapes.size() != layout.glyphs.size())
        throw Error(ErrorKind::InvalidArgument, "atlas fields: one shape per glyph");
    if (layout.settings.type == AtlasType::Sdf)
        throw Error(ErrorKind::InvalidArgument, "msdf_atlas_fields: an sdf atlas has one channel");
}

// Box values (r, g, b, a) per texel -> the layout type's channels, corrected and encoded.
std::vector<float> encode_box(const AtlasLayout& layout, const AtlasGlyph& g,
                              const std::vector<std::array<double, 4>>& d) {
    const double range = layout.settings.pxrange;
    const AtlasType type = layout.settings.type;
    const int channels = atlas_channels(type);
    const std::size_t n = std::size_t(g.width) * g.height;
    std::vector<float> box(n * std::size_t(channels));
    for (std::size_t i = 0; i < n; ++i) {
        if (type == AtlasType::Psdf) {
            box[i] = static_cast<float>(0.5 + d[i][0] / range);
            continue;
        }
        for (int k = 0; k < channels; ++k)
            box[i * channels + k] = static_cast<float>(0.5 + d[i][std::size_t(k)] / range);
    }
    if (channels >= 3) correct_msdf_clashes(box, g.width, g.height, channels, kClashPixels / range);
    for (float& v : box)
        v = std::clamp(v, 0.0f, 1.0f);
    return box;
}

// The pixel centres of a box in box pixels (y up), top row first.
Vec2 centre(const AtlasGlyph& g, int col, int row) {
    return {col + 0.5, g.height - row - 0.5};
}

// Channels of pair (a, b) sorted by |b - a|, largest first; msdfgen's pixel clash test.
bool clashes(const float* a, const float* b, double threshold) {
    float a0 = a[0], a1 = a[1], a2 = a[2], b0 = b[0], b1 = b[1], b2 = b[2];
    if (std::fabs(b0 - a0) < std::fabs(b1 - a1)) std::swap(a0, a1), std::swap(b0, b1);
    if (std::fabs(b1 - a1) < std::fabs(b2 - a2)) {
        std::swap(a1, a2), std::swap(b1, b2);
        if (std::fabs(b0 - a0) < std::fabs(b1 - a1)) std::swap(a0, a1), std::swap(b0, b1);
    }
    return std::fabs(b1 - a1) >= threshold && !(b0 == b1 && b0 == b2) &&
           std::fabs(a2 - 0.5f) >= std::fabs(b2 - 0.5f);
}

float median3f(float a, float b, float c) {
    return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

} // namespace

ColouredBoxShape coloured_box_shape(const AtlasLayout& layout, const AtlasGlyph& g,
                                    const Shape& font_shape, bool white) {
    GlyphFit fit;
    fit.scale = layout.scale();
    fit.offset = {-double(g.left), -double(g.bottom)};
    PrepareOptions options;
    options.cubic_tolerance = 1e-3; // atlas pixels, as box_shape
    const Shape boxed = transform_shape(font_shape, fit);
    // Coloured as the filled region's boundary, so that where contours overlap their crossings
    // are corners too; the source contours when the visible pieces do not chain.
    const std::optional<Shape> outline =
        visible_outline(prepare_shape(boxed, options), kChainTolerance);
    ColouredShape coloured = colour_edges(outline ? *outline : boxed);
    if (white) std::fill(coloured.colour.begin(), coloured.colour.end(), kEdgeWhite);
    ColouredBoxShape out;
    out.shape = prepare_shape(coloured.shape, options);
    out.channels = segment_channels(out.shape, coloured.colour);
    return out;
}

std::size_t correct_msdf_clashes(std::vector<float>& box, int width, int height, int channels,
                                 double threshold) {
    if (channels < 3 || box.size() != std::size_t(width) * height * std::size_t(channels))
        throw Error(ErrorKind::InvalidArgument, "correct_msdf_clashes: the box's size");
    auto at = [&](int x, int y) { return box.data() + (std::size_t(y) * width + x) * channels; };
    std::size_t total = 0;
    std::vector<std::pair<int, int>> found;
    auto equalise = [&]() {
        for (auto [x, y] : found) {
            float* p = at(x, y);
            p[0] = p[1] = p[2] = median3f(p[0], p[1], p[2]);
        }
        total += found.size();
        found.clear();
    };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float* p = at(x, y);
            if ((x > 0 && clashes(p, at(x - 1, y), threshold)) ||
                (x < width - 1 && clashes(p, at(x + 1, y), threshold)) ||
                (y > 0 && clashes(p, at(x, y - 1), threshold)) ||
                (y < height - 1 && clashes(p, at(x, y + 1), threshold)))
                found.push_back({x, y});
        }
    equalise();
    const double diagonal = 2 * threshold;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float* p = at(x, y);
            if ((x > 0 && y > 0 && clashes(p, at(x - 1, y - 1), diagonal)) ||
                (x < width - 1 && y > 0 && clashes(p, at(x + 1, y - 1), diagonal)) ||
                (x > 0 && y < height - 1 && clashes(p, at(x - 1, y + 1), diagonal)) ||
                (x < width - 1 && y < height - 1 && clashes(p, at(x + 1, y + 1), diagonal)))
                found.push_back({x, y});
        }
    equalise();
    return total;
}

AtlasImages msdf_atlas_fields(Runtime& rt, const AtlasLayout& layout,
                              const std::vector<ColouredBoxShape>& shapes) {
    check(layout, shapes);
    std::vector<const PreparedShape*> ptrs;
    std::vector<std::vector<std::uint32_t>> channels;
    std::vector<std::size_t> boxed;
    for (std::size_t i = 0; i < layout.glyphs.size(); ++i)
        if (layout.glyphs[i].has_box() && !shapes[i].shape.empty()) {
            ptrs.push_back(&shapes[i].shape);
            channels.push_back(shapes[i].channels);
            boxed.push_back(i);
        }
    AtlasImages out = blank_atlas_pages(layout);
    if (ptrs.empty()) return out;
    MsdfSampler sampler(rt);
    DeviceColouredShapes device = sampler.upload(ptrs, channels);
    constexpr std::size_t kChunkPoints = std::size_t(1) << 22;
    for (std::size_t first = 0; first < boxed.size();) {
        std::vector<Vec2> points;
        std::vector<std::uint32_t> owner;
        std::size_t last = first;
        for (; last < boxed.size() && (last == first || points.size() < kChunkPoints); ++last) {
            const AtlasGlyph& g = layout.glyphs[boxed[last]];
            for (int row = 0; row < g.height; ++row)
                for (int col = 0; col < g.width; ++col) {
                    points.push_back(centre(g, col, row));
                    owner.push_back(static_cast<std::uint32_t>(last));
                }
        }
        std::vector<std::array<float, 4>> d = sampler.sample_points(device, points, owner);
        std::size_t at = 0;
        for (std::size_t k = first; k < last; ++k) {
            const AtlasGlyph& g = layout.glyphs[boxed[k]];
            std::vector<std::array<double, 4>> box(std::size_t(g.width) * g.height);
            for (auto& v : box) {
                for (std::size_t c = 0; c < 4; ++c)
                    v[c] = d[at][c];
                ++at;
            }
            place_box(layout, g, encode_box(layout, g, box), out);
        }
        first = last;
    }
    return out;
}

AtlasImages msdf_atlas_fields_reference(const AtlasLayout& layout,
                                        const std::vector<ColouredBoxShape>& shapes) {
    check(layout, shapes);
    AtlasImages out = blank_atlas_pages(layout);
    for (std::size_t i = 0; i < layout.glyphs.size(); ++i) {
        const AtlasGlyph& g = layout.glyphs[i];
        if (!g.has_box() || shapes[i].shape.empty()) continue;
        std::vector<std::array<double, 4>> box;
        for (int row = 0; row < g.height; ++row)
            for (int col = 0; col < g.width; ++col)
                box.push_back(
                    msdf_reference(shapes[i].shape, shapes[i].channels, centre(g, col, row)));
        place_box(layout, g, encode_box(layout, g, box), out);
    }
    return out;
}

} // namespace noc

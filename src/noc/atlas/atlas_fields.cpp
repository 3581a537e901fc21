#include "noc/atlas/atlas_fields.hpp"

#include "noc/geometry/glyph_fit.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_reference.hpp"
#include "noc/sdf/sdf_sampler.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>
#include <cmath>

namespace noc {

namespace {

void check_shapes(const AtlasLayout& layout, const std::vector<PreparedShape>& shapes) {
    if (shapes.size() != layout.glyphs.size())
        throw Error(ErrorKind::InvalidArgument, "atlas fields: one shape per glyph");
}

AtlasImages blank_pages(const AtlasLayout& layout) {
    AtlasImages out;
    for (const AtlasPage& p : layout.pages)
        out.pages.emplace_back(std::size_t(p.width) * p.height, 0.0f);
    return out;
}

} // namespace

AtlasImages blank_atlas_pages(const AtlasLayout& layout) {
    AtlasImages out;
    out.channels = atlas_channels(layout.settings.type);
    for (const AtlasPage& p : layout.pages)
        out.pages.emplace_back(std::size_t(p.width) * p.height * std::size_t(out.channels), 0.0f);
    return out;
}

PreparedShape box_shape(const AtlasLayout& layout, const AtlasGlyph& g, const Shape& font_shape) {
    GlyphFit fit;
    fit.scale = layout.scale();
    fit.offset = {-double(g.left), -double(g.bottom)};
    PrepareOptions options;
    options.cubic_tolerance = 1e-3; // atlas pixels
    return prepare_shape(transform_shape(font_shape, fit), options);
}

void place_box(const AtlasLayout& layout, const AtlasGlyph& g, const std::vector<float>& box,
               AtlasImages& images) {
    if (!g.has_box()) return;
    const AtlasPage& page = layout.pages.at(static_cast<std::size_t>(g.page));
    std::vector<float>& dst = images.pages.at(static_cast<std::size_t>(g.page));
    const std::ptrdiff_t c = images.channels;
    if (box.size() != std::size_t(g.width) * g.height * std::size_t(c))
        throw Error(ErrorKind::InvalidArgument, "place_box: the box's size");
    for (int row = 0; row < g.height; ++row)
        std::copy(box.begin() + std::ptrdiff_t(row) * g.width * c,
                  box.begin() + std::ptrdiff_t(row + 1) * g.width * c,
                  dst.begin() + (std::ptrdiff_t(g.y + row) * page.width + g.x) * c);
}

AtlasImages exact_atlas_fields(Runtime& rt, const AtlasLayout& layout,
                               const std::vector<PreparedShape>& shapes) {
    check_shapes(layout, shapes);
    std::vector<const PreparedShape*> ptrs;
    std::vector<std::size_t> boxed;
    for (std::size_t i = 0; i < layout.glyphs.size(); ++i)
        if (layout.glyphs[i].has_box() && !shapes[i].empty()) {
            ptrs.push_back(&shapes[i]);
            boxed.push_back(i);
        }
    AtlasImages out = blank_pages(layout);
    if (ptrs.empty()) return out;
    SdfSampler sampler(rt);
    DeviceShapes device = sampler.upload(ptrs);
    // Launches of about 4M points each, so the host and device copies stay small.
    constexpr std::size_t kChunkPoints = std::size_t(1) << 22;
    for (std::size_t first = 0; first < boxed.size();) {
        std::vector<Vec2> points;
        std::vector<std::uint32_t> owner;
        std::size_t last = first;
        for (; last < boxed.size() && (last == first || points.size() < kChunkPoints); ++last) {
            const AtlasGlyph& g = layout.glyphs[boxed[last]];
            for (int row = 0; row < g.height; ++row)
                for (int col = 0; col < g.width; ++col) {
                    points.push_back({col + 0.5, g.height - row - 0.5});
                    owner.push_back(static_cast<std::uint32_t>(last));
                }
        }
        SdfSamples d = sampler.sample_points(device, points, owner);
        std::size_t at = 0;
        for (std::size_t k = first; k < last; ++k) {
            const AtlasGlyph& g = layout.glyphs[boxed[k]];
            std::vector<float> box(std::size_t(g.width) * g.height);
            for (float& v : box)
                v = static_cast<float>(encode_atlas_distance(d.d[at++], layout.settings.pxrange));
            place_box(layout, g, box, out);
        }
        first = last;
    }
    return out;
}

AtlasImages exact_atlas_fields_reference(const AtlasLayout& layout,
                                         const std::vector<PreparedShape>& shapes) {
    check_shapes(layout, shapes);
    AtlasImages out = blank_pages(layout);
    for (std::size_t i = 0; i < layout.glyphs.size(); ++i) {
        const AtlasGlyph& g = layout.glyphs[i];
        if (!g.has_box() || shapes[i].empty()) continue;
        std::vector<float> box(std::size_t(g.width) * g.height);
        for (int row = 0; row < g.height; ++row)
            for (int col = 0; col < g.width; ++col)
                box[std::size_t(row) * g.width + col] = static_cast<float>(encode_atlas_distance(
                    signed_distance(shapes[i], {col + 0.5, g.height - row - 0.5}),
                    layout.settings.pxrange));
        place_box(layout, g, box, out);
    }
    return out;
}

int atlas_infer_size(const AtlasLayout& layout, const NocPack& pack,
                     const std::vector<std::uint32_t>& pack_glyph_of) {
    const double S = pack.texture_size;
    double need = S;
    for (std::size_t i = 0; i < layout.glyphs.size(); ++i) {
        if (!layout.glyphs[i].has_box()) continue;
        const PackGlyph& pg = pack.glyphs.at(pack_glyph_of.at(i));
        if (!(pg.fit_scale > 0))
            throw Error(ErrorKind::PackFormat, "atlas: pack glyph with a non-positive fit scale");
        need = std::max(need, S * layout.scale() / pg.fit_scale);
    }
    return static_cast<int>(std::min<double>(std::ceil(need - 1e-9), kMaxAtlasInferSize));
}

double atlas_refine_texels(const AtlasLayout& layout, const NocPack& pack,
                           const std::vector<std::uint32_t>& pack_glyph_of) {
    double band = PackTextures::kRefineTexels;
    for (std::size_t i = 0; i < layout.glyphs.size(); ++i) {
        if (!layout.glyphs[i].has_box()) continue;
        const PackGlyph& pg = pack.glyphs.at(pack_glyph_of.at(i));
        band =
            std::max(band, (0.5 * layout.settings.pxrange + 1.5) * pg.fit_scale / layout.scale());
    }
    return std::min(band, pack.spread + 1);
}

void resample_model_box(const AtlasLayout& layout, const AtlasGlyph& g, const PackGlyph& pg,
                        const NocPack& pack, const float* texture, int N, float* box) {
    const double S = pack.texture_size, to_n = N / S;
    // Model value v is 0.5 + d / (2 r) with d in texels of the S grid: d / fit_scale font units,
    // times the atlas scale in atlas pixels.
    const double to_px = 2.0 * pack.spread / pg.fit_scale * layout.scale();
    for (int row = 0; row < g.height; ++row)
        for (int col = 0; col < g.width; ++col) {
            Vec2 f = atlas_pixel_centre(layout, g, col, row);
            // Into the model's domain (S-grid texels, y up), then the N grid's texel indices.
            double X = (pg.fit_scale * f.x + pg.fit_offset_x) * to_n;
            double Y = (pg.fit_scale * f.y + pg.fit_offset_y) * to_n;
            // Clamped first (the same samples: clamp to edge), so an absurd fit from a hostile
            // pack cannot overflow the sampler's integer conversion.
            X = std::isfinite(X) ? std::clamp(X, -1.0, N + 1.0) : -1.0;
            Y = std::isfinite(Y) ? std::clamp(Y, -1.0, N + 1.0) : -1.0;
            double v = bilinear_reference(texture, N, X - 0.5, N - Y - 0.5);
            // Where the model is saturated (its range, r texels of the fit square, ends there)
            // the distance is only known to be beyond that range: fully outside or inside.
            // For small glyphs the range can be under half the atlas's; encoding the bound
            // would leave a grey halo around them.
            double e = v <= 0   ? 0.0
                       : v >= 1 ? 1.0
                                : encode_atlas_distance((v - 0.5) * to_px, layout.settings.pxrange);
            box[std::size_t(row) * g.width + col] = static_cast<float>(e);
        }
}

AtlasImages pack_atlas_fields(Runtime& rt, const AtlasLayout& layout, const NocPack& pack,
                              const std::vector<std::uint32_t>& pack_glyph_of,
                              PoolBackend backend) {
    if (pack_glyph_of.size() != layout.glyphs.size())
        throw Error(ErrorKind::InvalidArgument, "atlas fields: one pack glyph per glyph");
    const int N = atlas_infer_size(layout, pack, pack_glyph_of);
    std::vector<std::size_t> boxed;
    for (std::size_t i = 0; i < layout.glyphs.size(); ++i)
        if (layout.glyphs[i].has_box()) boxed.push_back(i);
    AtlasImages out = blank_pages(layout);
    const double band = atlas_refine_texels(layout, pack, pack_glyph_of);
    const std::size_t per_texture = std::size_t(N) * N * sizeof(float);
    const std::size_t batch = std::max<std::size_t>(1, (std::size_t(256) << 20) / per_texture);
    std::vector<const NocPack*> packs{&pack};
    for (std::size_t first = 0; first < boxed.size(); first += batch) {
        std::size_t n = std::min(batch, boxed.size() - first);
        std::vector<PackGlyphRef> refs;
        for (std::size_t k = 0; k < n; ++k)
            refs.push_back({0, pack_glyph_of[boxed[first + k]]});
        PackTextures textures(rt, packs, refs, N, backend, 0, band);
        std::vector<float> tex = textures.read();
        for (std::size_t k = 0; k < n; ++k) {
            const AtlasGlyph& g = layout.glyphs[boxed[first + k]];
            std::vector<float> box(std::size_t(g.width) * g.height);
            resample_model_box(layout, g, pack.glyphs[refs[k].glyph], pack,
                               tex.data() + k * std::size_t(N) * N, N, box.data());
            place_box(layout, g, box, out);
        }
    }
    return out;
}

} // namespace noc

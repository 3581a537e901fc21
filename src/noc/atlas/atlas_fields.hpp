#pragma once
// The distance field of every atlas box (docs/design.md, "Atlas"), encoded as msdf-atlas-gen's
// `sdf` type (atlas_layout.hpp): from a font, the exact signed distance to the outline; from a
// pack, each glyph's model evaluated at the box's pixel centres mapped into its own fit domain.
#include "noc/atlas/atlas_layout.hpp"
#include "noc/export/noc_atlas_export.h"
#include "noc/geometry/prepared_shape.hpp"
#include "noc/inference/pool_backend.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/runtime.hpp"

#include <vector>

namespace noc {

// One float page per layout page (width × height pixels of `channels` interleaved values, top
// row first), 0 where no box lies.
struct NOC_ATLAS_EXPORT AtlasImages {
    std::vector<std::vector<float>> pages;
    int channels = 1;
};
// Pages of zeros for the layout, with its type's channels.
NOC_ATLAS_EXPORT AtlasImages blank_atlas_pages(const AtlasLayout& layout);

// The outline of glyph g in its box's pixel units: x right from the box's left edge, y up
// from its bottom edge (so box pixel (col, row from top) has its centre at
// (col + 0.5, height - row - 0.5)).
NOC_ATLAS_EXPORT PreparedShape box_shape(const AtlasLayout& layout, const AtlasGlyph& g,
                                         const Shape& font_shape);

// Exact fields: shapes[i] is glyph i's box_shape (empty for glyphs without a box). One launch of
// the SDF kernel over every box pixel.
NOC_ATLAS_EXPORT AtlasImages exact_atlas_fields(Runtime& runtime, const AtlasLayout& layout,
                                                const std::vector<PreparedShape>& shapes);
// The plain C++ twin (double precision signed_distance).
NOC_ATLAS_EXPORT AtlasImages exact_atlas_fields_reference(const AtlasLayout& layout,
                                                          const std::vector<PreparedShape>& shapes);

// The square inference size for a pack's models in this layout: the smallest N at which every
// glyph's inferred texels are no farther apart than the atlas pixels (N >= S · (pixels per font
// unit) / fit_scale), never below the pack's trained size S, at most kMaxAtlasInferSize.
constexpr int kMaxAtlasInferSize = 1024;
NOC_ATLAS_EXPORT int atlas_infer_size(const AtlasLayout& layout, const NocPack& pack,
                                      const std::vector<std::uint32_t>& pack_glyph_of);

// Re-inference past S runs the network only near the outline: there it must reach past half
// the range and 1.5 pixels of bilinear support in every glyph, in texels of the S grid (at
// least PackTextures::kRefineTexels, at most the spread + 1, past which the model saturates).
NOC_ATLAS_EXPORT double atlas_refine_texels(const AtlasLayout& layout, const NocPack& pack,
                                            const std::vector<std::uint32_t>& pack_glyph_of);

// Glyph i of the layout is pack glyph pack_glyph_of[i] (ignored for glyphs without a box).
// Inferred by batch-fused inference at atlas_infer_size (coarse to fine past S, the network run
// within atlas_refine_texels of the outline), in batches that keep the pool under 256 MiB,
// then resampled (bilinear, clamp to edge) into the boxes.
NOC_ATLAS_EXPORT AtlasImages pack_atlas_fields(Runtime& runtime, const AtlasLayout& layout,
                                               const NocPack& pack,
                                               const std::vector<std::uint32_t>& pack_glyph_of,
                                               PoolBackend backend);
// One glyph's box from its texture inferred at size N (top row first): what pack_atlas_fields
// does per glyph. box: width × height floats, top row first.
NOC_ATLAS_EXPORT void resample_model_box(const AtlasLayout& layout, const AtlasGlyph& g,
                                         const PackGlyph& pg, const NocPack& pack,
                                         const float* texture, int N, float* box);

// Copies a box (width × height pixels of images.channels values, top row first) into its page.
NOC_ATLAS_EXPORT void place_box(const AtlasLayout& layout, const AtlasGlyph& g,
                                const std::vector<float>& box, AtlasImages& images);

} // namespace noc

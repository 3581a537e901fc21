#pragma once
// Text in baked fonts through the real-time renderer: the packs' textures inferred once into
// a texture pool (any number of pages), then each text shaped with HarfBuzz, placed, and
// rasterized into an RGBA8 image sized to it. What `noc render` runs.
#include "noc/export/noc_api_export.h"
#include "noc/image/image_io.hpp"
#include "noc/inference/pool_backend.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/render/effect_style.hpp"
#include "noc/render/raster_timings.hpp"
#include "noc/runtime/runtime.hpp"
#include "noc/style/style_graph.hpp"
#include "noc/text/shaping_font.hpp"
#include "noc/text/text_layout.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace noc {

class PackTextures;
class Rasterizer;

struct NOC_API_EXPORT FrameStyle {
    float background[4] = {0, 0, 0, 1}; // straight RGBA
    float padding = 16;                 // pixels around the text
    EffectStyle effects;
    StyleGraph style; // drawn instead of the effects when it has layers (style/style_file.hpp)
};

struct NOC_API_EXPORT TextRendererOptions {
    int face_index = 0;                 // of the font file (the constructor taking a path)
    std::optional<PoolBackend> backend; // default: the device's
    std::uint32_t slots_per_page = 0;   // texture pool page size; 0: the pool's default
};

struct NOC_API_EXPORT TextRenderTimings {
    double inference_s = 0; // batch-fused inference of the packs (once, at construction)
    RasterTimings frame;    // the last render
};

class NOC_API_EXPORT TextRenderer {
  public:
    // `packs`: glyphs of one font (any number of packs); `font`: that font, for shaping
    // (pipeline/pack_font.hpp finds and verifies it). Throws before any device work when the
    // packs disagree.
    TextRenderer(Runtime& runtime, std::vector<NocPack> packs, ShapingFont font,
                 const TextRendererOptions& options = {});
    // The same with the font read from a file.
    TextRenderer(Runtime& runtime, std::vector<NocPack> packs, const std::string& font_path,
                 const TextRendererOptions& options = {});
    ~TextRenderer();
    TextRenderer(TextRenderer&&) noexcept;
    TextRenderer& operator=(TextRenderer&&) noexcept;

    // Lays out `text` (UTF-8) and renders it; throws InvalidArgument for a text with no
    // visible glyph and MissingGlyph for one the packs lack.
    Rgba8Image render(const std::string& text, const TextStyle& style = {},
                      const FrameStyle& frame = {});
    const TextRenderTimings& timings() const { return timings_; }
    // Where the last render started the first line's baseline: pixels from the image's
    // top-left corner, y down, fractional (the frame is the text's extent plus the padding).
    // An atlas reader that starts there draws the text where this renderer did.
    float origin_x() const { return origin_x_; }
    float origin_y() const { return origin_y_; }
    // The textures drawn: glyphs().glyphs.size() × S² floats (S the packs' texture size),
    // texture t of glyph t, top row first — as inferred, or as set.
    std::vector<float> textures() const;
    // Draws these textures instead (the same layout: an edit's texels, arrays made elsewhere);
    // throws InvalidArgument, before any upload, on another size or a value that is not finite.
    void set_textures(const std::vector<float>& texels);
    // Replaces glyph `glyph`'s texture (texture t of glyphs()) in the pool with `texels`
    // (texture size² values, top row first) until the renderer is made again: a texture-mode
    // edit (feedback/glyph_edit.hpp) shown in the text. Throws InvalidArgument.
    void replace_texture(std::uint32_t glyph, const std::vector<float>& texels);
    // The packs' glyphs as one pack (texture t of the layouts is glyph t of this).
    const NocPack& glyphs() const { return all_; }

  private:
    Runtime* runtime_;
    std::vector<NocPack> packs_;
    ShapingFont font_;
    NocPack all_;
    std::unique_ptr<PackTextures> textures_;
    std::unique_ptr<Rasterizer> rasterizer_;
    TextRenderTimings timings_;
    float origin_x_ = 0, origin_y_ = 0;
};

} // namespace noc

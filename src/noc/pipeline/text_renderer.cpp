#include "noc/pipeline/text_renderer.hpp"

#include "noc/inference/pack_textures.hpp"
#include "noc/render/rasterizer.hpp"
#include "noc/runtime/errors.hpp"

#include <cmath>
#include <map>
#include <set>

namespace noc {

TextRenderer::TextRenderer(Runtime& rt, std::vector<NocPack> packs, const std::string& font_path,
                           const TextRendererOptions& options)
    : TextRenderer(rt, std::move(packs), ShapingFont::from_file(font_path, options.face_index),
                   options) {}

TextRenderer::TextRenderer(Runtime& rt, std::vector<NocPack> packs, ShapingFont font,
                           const TextRendererOptions& options)
    : runtime_(&rt), packs_(std::move(packs)), font_(std::move(font)) {
    const PoolBackend backend = options.backend.value_or(default_pool_backend(rt.info()));
    if (packs_.empty()) throw Error(ErrorKind::InvalidArgument, "text renderer: no packs");
    std::vector<const NocPack*> ptrs;
    for (const NocPack& p : packs_) {
        if (p.font_name != packs_[0].font_name)
            throw Error(ErrorKind::InvalidArgument,
                        "text renderer: the packs hold different fonts (" + packs_[0].font_name +
                            ", " + p.font_name + "); text is shaped with one font");
        if (p.has_font_identity && packs_[0].has_font_identity &&
            p.font.sha256 != packs_[0].font.sha256)
            throw Error(ErrorKind::InvalidArgument,
                        "text renderer: the packs of " + p.font_name +
                            " were baked from different font files (their SHA-256 differ)");
        ptrs.push_back(&p);
    }
    check_packs_compatible(ptrs);
    std::vector<PackGlyphRef> refs = all_pack_glyphs(ptrs);
    // Shape against the union of the packs: texture t is glyph refs[t].
    all_ = packs_[0];
    all_.glyphs.clear();
    all_.masks.clear();
    all_.params.clear();
    for (const PackGlyphRef& r : refs)
        all_.glyphs.push_back(packs_[r.pack].glyphs[r.glyph]);
    textures_ = std::make_unique<PackTextures>(rt, ptrs, refs, 0, backend, options.slots_per_page);
    timings_.inference_s = textures_->seconds();
    rasterizer_ = std::make_unique<Rasterizer>(
        rt, backend, backend == PoolBackend::Image ? FrameBackend::Image : FrameBackend::Buffer);
}

TextRenderer::~TextRenderer() = default;
TextRenderer::TextRenderer(TextRenderer&&) noexcept = default;
TextRenderer& TextRenderer::operator=(TextRenderer&&) noexcept = default;

std::vector<float> TextRenderer::textures() const {
    return textures_->read();
}

void TextRenderer::replace_texture(std::uint32_t glyph, const std::vector<float>& texels) {
    const std::size_t size = static_cast<std::size_t>(textures_->pool().size());
    if (glyph >= textures_->slots().size() || texels.size() != size * size)
        throw Error(ErrorKind::InvalidArgument,
                    "text renderer: a replaced texture names glyph " + std::to_string(glyph) +
                        " of " + std::to_string(textures_->slots().size()) + " with " +
                        std::to_string(texels.size()) + " texels (want " +
                        std::to_string(size * size) + ")");
    for (std::size_t i = 0; i < texels.size(); ++i)
        if (!std::isfinite(texels[i]))
            throw Error(ErrorKind::InvalidArgument,
                        "text renderer: texel " + std::to_string(i) + " of glyph " +
                            std::to_string(glyph) + "'s texture is not finite");
    textures_->pool().write(textures_->slots()[glyph], texels);
}

void TextRenderer::set_textures(const std::vector<float>& texels) {
    const std::size_t s = static_cast<std::size_t>(textures_->size()), texels_each = s * s;
    if (texels.size() != textures_->count() * texels_each)
        throw Error(ErrorKind::InvalidArgument,
                    "text renderer: " + std::to_string(texels.size()) + " texels for " +
                        std::to_string(textures_->count()) + " textures of " + std::to_string(s) +
                        "x" + std::to_string(s));
    // Every value checked before any upload, so a bad array changes nothing.
    for (std::size_t i = 0; i < texels.size(); ++i)
        if (!std::isfinite(texels[i]))
            throw Error(ErrorKind::InvalidArgument,
                        "text renderer: texel " + std::to_string(i) + " is not finite");
    for (std::size_t t = 0; t < textures_->count(); ++t)
        replace_texture(static_cast<std::uint32_t>(t),
                        std::vector<float>(texels.begin() + std::ptrdiff_t(t * texels_each),
                                           texels.begin() + std::ptrdiff_t((t + 1) * texels_each)));
}

Rgba8Image TextRenderer::render(const std::string& text, const TextStyle& style,
                                const FrameStyle& frame) {
    if (!(frame.padding >= 0 && frame.padding <= 4096))
        throw Error(ErrorKind::InvalidArgument, "text renderer: padding out of range");
    TextLayout lay = layout_text(font_, all_, text, style);
    if (lay.instances.empty())
        throw Error(ErrorKind::InvalidArgument, "text renderer: the text has no visible glyph");
    double w = std::ceil(lay.x1 - lay.x0) + 2 * frame.padding,
           h = std::ceil(lay.y1 - lay.y0) + 2 * frame.padding;
    if (!(w <= 16384 && h <= 16384))
        throw Error(ErrorKind::InvalidArgument,
                    "text renderer: the text is larger than 16384 pixels");
    Scene sc;
    sc.width = static_cast<int>(w);
    sc.height = static_cast<int>(h);
    std::copy(frame.background, frame.background + 4, sc.background);
    sc.effects = frame.effects;
    if (!frame.style.empty()) sc.styles = {frame.style};
    sc.margin = static_cast<float>(all_.margin);
    sc.instances = lay.instances;
    origin_x_ = frame.padding - lay.x0;
    origin_y_ = frame.padding - lay.y0;
    for (GlyphInstance& g : sc.instances) {
        g.x += origin_x_;
        g.y += origin_y_;
    }

    // The rasterizer samples up to NOC_FRAME_PAGES pool pages a frame; a text whose glyphs sit
    // on more is drawn from a scratch page holding just its glyphs.
    const std::vector<PoolSlot>& slots = textures_->slots();
    std::set<std::uint32_t> pages;
    for (const GlyphInstance& g : sc.instances)
        pages.insert(slots[g.texture].page);
    RasterTimings t;
    if (pages.size() <= kFramePages) {
        rasterizer_->set_scene(sc, slots);
        t = rasterizer_->render(textures_->pool(), 0.5f, static_cast<float>(all_.spread));
    } else {
        std::map<std::uint32_t, std::uint32_t> local;
        for (GlyphInstance& g : sc.instances) {
            auto it = local.emplace(g.texture, static_cast<std::uint32_t>(local.size())).first;
            g.texture = it->second;
        }
        TexturePool scratch(*runtime_, textures_->size(), textures_->pool().backend(),
                            static_cast<std::uint32_t>(local.size()));
        if (local.size() > scratch.slots_per_page())
            throw Error(ErrorKind::InvalidArgument,
                        "text renderer: the text uses " + std::to_string(local.size()) +
                            " different glyphs, more than one texture pool page holds (" +
                            std::to_string(scratch.slots_per_page()) + ")");
        std::vector<PoolSlot> compact = scratch.allocate(static_cast<std::uint32_t>(local.size()));
        for (const auto& kv : local)
            textures_->pool().copy(slots[kv.first], scratch, compact[kv.second]);
        rasterizer_->set_scene(sc, compact);
        t = rasterizer_->render(scratch, 0.5f, static_cast<float>(all_.spread));
    }
    timings_.frame = t;
    Rgba8Image out;
    out.width = sc.width;
    out.height = sc.height;
    out.pixels = rasterizer_->read_frame();
    return out;
}

} // namespace noc

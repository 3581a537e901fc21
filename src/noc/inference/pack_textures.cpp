#include "noc/inference/pack_textures.hpp"

#include "noc/inference/mask_refinement.hpp"
#include "noc/runtime/errors.hpp"

namespace noc {

namespace {

// Near the outline, in normalised sdf, where re-inference runs the network.
double refine_band(const NocPack& pack, double texels) {
    if (!(texels > 0 && texels <= 1e6))
        throw Error(ErrorKind::InvalidArgument, "pack textures: refinement band out of range");
    return texels / (2 * pack.spread);
}

int checked_size(const std::vector<const NocPack*>& packs, int size) {
    if (packs.empty()) throw Error(ErrorKind::InvalidArgument, "no packs to infer");
    if (size == 0) return static_cast<int>(packs[0]->texture_size);
    if (size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument,
                    "inference size " + std::to_string(size) + " is outside 1..4096");
    return size;
}

} // namespace

std::vector<PackGlyphRef> all_pack_glyphs(const std::vector<const NocPack*>& packs) {
    std::vector<PackGlyphRef> out;
    for (std::uint32_t p = 0; p < packs.size(); ++p)
        for (std::uint32_t g = 0; g < packs[p]->glyphs.size(); ++g)
            out.push_back({p, g});
    return out;
}

void check_packs_compatible(const std::vector<const NocPack*>& packs,
                            const std::vector<std::string>& labels) {
    auto label = [&](std::size_t i) {
        return i < labels.size() ? labels[i] : "pack " + std::to_string(i);
    };
    for (std::size_t p = 1; p < packs.size(); ++p)
        if (packs[p]->config != packs[0]->config ||
            packs[p]->texture_size != packs[0]->texture_size)
            throw Error(ErrorKind::InvalidArgument,
                        label(p) + ": a different model configuration or texture size than " +
                            label(0));
}

PackTextures::PackTextures(Runtime& rt, const std::vector<const NocPack*>& packs,
                           std::vector<PackGlyphRef> glyphs, int size, PoolBackend backend,
                           std::uint32_t slots_per_page, double refine_texels)
    : glyphs_(std::move(glyphs)), pool_(rt, checked_size(packs, size), backend, slots_per_page) {
    check_packs_compatible(packs);
    for (const PackGlyphRef& r : glyphs_)
        if (r.pack >= packs.size() || r.glyph >= packs[r.pack]->glyphs.size())
            throw Error(ErrorKind::InvalidArgument, "pack textures: glyph reference out of range");
    const NocPack& first = *packs[0];
    const int S = static_cast<int>(first.texture_size);
    const std::uint32_t N = static_cast<std::uint32_t>(glyphs_.size());
    std::vector<CacheBufferLayout> layouts;
    for (const NocPack* p : packs)
        layouts.emplace_back(p->config, static_cast<std::uint32_t>(p->glyphs.size()));
    std::vector<float> scratch;
    CacheBuffer cache(rt, first.config, N, [&](std::uint32_t i) -> const std::vector<float>& {
        const PackGlyphRef& r = glyphs_[i];
        scratch = layouts[r.pack].gather_model(r.glyph, packs[r.pack]->params);
        return scratch;
    });
    const std::size_t n = std::size_t(S) * S;
    std::vector<std::uint8_t> masks;
    masks.reserve(n * N);
    for (const PackGlyphRef& r : glyphs_) {
        const std::vector<std::uint8_t>& m = packs[r.pack]->masks;
        masks.insert(masks.end(), m.begin() + r.glyph * n, m.begin() + (r.glyph + 1) * n);
    }
    BatchFusedInference bfi(rt, first.config, backend, default_bfi_options(rt.info()));
    if (pool_.size() != S) {
        TexturePool coarse(rt, S, backend);
        std::vector<PoolSlot> cs = coarse.allocate(N);
        BfiStats st = bfi.run(bfi.plan(cache, masks, S, cs), cache, coarse);
        seconds_ += st.seconds;
        launches_ += st.launches;
        masks = refine_masks(coarse.read(cs), masks, S, pool_.size(),
                             refine_band(first, refine_texels));
    }
    slots_ = pool_.allocate(N);
    plan_ = bfi.plan(cache, masks, pool_.size(), slots_);
    BfiStats st = bfi.run(plan_, cache, pool_);
    seconds_ += st.seconds;
    launches_ += st.launches;
}

std::vector<float> PackTextures::read() const {
    return pool_.read(slots_);
}

} // namespace noc

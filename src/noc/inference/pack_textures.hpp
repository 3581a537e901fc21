#pragma once
// The textures of baked packs on the device: the chosen glyphs' models gathered into one cache
// buffer and inferred by batch-fused inference into a texture pool (any number of pages), at
// the packs' texture size or another one (coarse to fine: inferred at the trained size first,
// the mask refined from that texture, then re-inferred; mask_refinement.hpp).
#include "noc/export/noc_core_export.h"
#include "noc/inference/batch_fused_inference.hpp"
#include "noc/inference/texture_pool.hpp"
#include "noc/pack/nocpack.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

struct NOC_CORE_EXPORT PackGlyphRef {
    std::uint32_t pack = 0;  // index into the packs
    std::uint32_t glyph = 0; // index into that pack's glyphs
};

// Every glyph of every pack, in pack order.
NOC_CORE_EXPORT std::vector<PackGlyphRef> all_pack_glyphs(const std::vector<const NocPack*>& packs);

// Throws InvalidArgument unless the packs share one model configuration and texture size;
// `labels` (file names) name the offending pack.
NOC_CORE_EXPORT void check_packs_compatible(const std::vector<const NocPack*>& packs,
                                            const std::vector<std::string>& labels = {});

class NOC_CORE_EXPORT PackTextures {
  public:
    // Texture t of the pool is glyphs[t]; size 0 means the packs' texture size;
    // slots_per_page 0 means the pool's default page size. Re-inference at another size runs
    // the network within refine_texels (texels of the trained grid) of the outline and leaves
    // the rest 0 or 1; renders need kRefineTexels, an atlas with a wide range more.
    static constexpr double kRefineTexels = 1.5;
    PackTextures(Runtime& runtime, const std::vector<const NocPack*>& packs,
                 std::vector<PackGlyphRef> glyphs, int size = 0,
                 PoolBackend backend = PoolBackend::Buffer, std::uint32_t slots_per_page = 0,
                 double refine_texels = kRefineTexels);

    int size() const { return pool_.size(); }
    std::size_t count() const { return glyphs_.size(); }
    const std::vector<PackGlyphRef>& glyphs() const { return glyphs_; }
    const std::vector<PoolSlot>& slots() const { return slots_; }
    TexturePool& pool() { return pool_; }
    const TexturePool& pool() const { return pool_; }
    // Batch-fused inference at the final size (the coarse pass, if any, is in seconds()).
    const BfiPlan& plan() const { return plan_; }
    double seconds() const { return seconds_; }
    std::size_t launches() const { return launches_; }
    // Every texture read back, back to back (count() × size² floats, top row first).
    std::vector<float> read() const;

  private:
    std::vector<PackGlyphRef> glyphs_;
    TexturePool pool_;
    std::vector<PoolSlot> slots_;
    BfiPlan plan_;
    double seconds_ = 0;
    std::size_t launches_ = 0;
};

} // namespace noc

#include "noc/pipeline/infer.hpp"

#include "noc/inference/pack_textures.hpp"

namespace noc {

InferredTextures infer(Runtime& rt, const NocPack& pack, int size) {
    return infer(rt, pack, size, default_pool_backend(rt.info()));
}

InferredTextures infer(Runtime& rt, const NocPack& pack, int size, PoolBackend backend) {
    std::vector<const NocPack*> packs{&pack};
    InferredTextures out;
    out.count = pack.glyphs.size();
    out.size = size > 0 ? size : static_cast<int>(pack.texture_size);
    if (out.count == 0) return out;
    PackTextures textures(rt, packs, all_pack_glyphs(packs), size, backend);
    out.texels = textures.read();
    return out;
}

} // namespace noc

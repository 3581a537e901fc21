#include "noc/pipeline/infer.hpp"

#include "noc/inference/pack_textures.hpp"
#include "noc/runtime/errors.hpp"

#include <string>

namespace noc {

void check_infer_size(const NocPack& pack, int size) {
    if (size == 0) return;
    if (size < kMinInferSize || size > kMaxInferSize)
        throw Error(ErrorKind::InvalidArgument, "inference size " + std::to_string(size) +
                                                    " is outside " + std::to_string(kMinInferSize) +
                                                    ".." + std::to_string(kMaxInferSize));
    const double bytes = double(pack.glyphs.size()) * size * size * sizeof(float);
    if (bytes > double(kMaxInferBytes))
        throw Error(ErrorKind::InvalidArgument,
                    "inference size " + std::to_string(size) + " for " +
                        std::to_string(pack.glyphs.size()) + " glyphs needs " +
                        std::to_string(static_cast<long long>(bytes / (1 << 20))) +
                        " MiB of textures, more than " + std::to_string(kMaxInferBytes >> 20) +
                        " MiB");
}

InferredTextures infer(Runtime& rt, const NocPack& pack, int size) {
    return infer(rt, pack, size, default_pool_backend(rt.info()));
}

InferredTextures infer(Runtime& rt, const NocPack& pack, int size, PoolBackend backend) {
    check_infer_size(pack, size);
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

#include "noc/inference/reference_texture.hpp"

#include "noc/model/model_reference.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>

namespace noc {

std::vector<float> reference_texture(const ModelConfig& config, const std::vector<float>& model,
                                     const std::vector<std::uint8_t>& mask, int size) {
    std::size_t n = std::size_t(size) * size;
    if (mask.size() != n) throw Error(ErrorKind::InvalidArgument, "reference_texture: mask size");
    std::vector<float> out(n);
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) {
            std::size_t i = std::size_t(r) * size + c;
            if (mask[i] != mask_byte(MaskState::Band)) {
                out[i] = mask[i] == mask_byte(MaskState::Interior) ? 1.0f : 0.0f;
                continue;
            }
            Vec2 p = texel_centre(c, r, size);
            out[i] = static_cast<float>(
                std::clamp(ref_predict(config, model, {p.x / size, p.y / size}), 0.0, 1.0));
        }
    return out;
}

} // namespace noc

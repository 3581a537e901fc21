#include "noc/inference/mask_refinement.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>

namespace noc {

std::vector<std::uint8_t> resample_masks(const std::vector<std::uint8_t>& masks, int from, int to) {
    std::size_t nf = std::size_t(from) * from, nt = std::size_t(to) * to;
    if (from < 1 || to < 1 || masks.size() % nf)
        throw Error(ErrorKind::InvalidArgument, "resample_masks: sizes do not match");
    std::size_t models = masks.size() / nf;
    std::vector<std::uint8_t> out(models * nt);
    for (std::size_t m = 0; m < models; ++m)
        for (int r = 0; r < to; ++r)
            for (int c = 0; c < to; ++c) {
                int sr = std::min(from - 1, static_cast<int>((r + 0.5) * from / to));
                int sc = std::min(from - 1, static_cast<int>((c + 0.5) * from / to));
                out[m * nt + std::size_t(r) * to + c] = masks[m * nf + std::size_t(sr) * from + sc];
            }
    return out;
}

std::vector<std::uint8_t> refine_masks(const std::vector<float>& textures,
                                       const std::vector<std::uint8_t>& masks, int from, int to,
                                       double near_sdf) {
    std::size_t nf = std::size_t(from) * from, nt = std::size_t(to) * to;
    if (from < 1 || to < 1 || masks.size() % nf || textures.size() != masks.size() ||
        !(near_sdf > 0))
        throw Error(ErrorKind::InvalidArgument, "refine_masks: sizes do not match");
    std::vector<std::uint8_t> out = resample_masks(masks, from, to);
    std::size_t models = masks.size() / nf;
    for (std::size_t m = 0; m < models; ++m) {
        const float* t = textures.data() + m * nf;
        for (int r = 0; r < to; ++r)
            for (int c = 0; c < to; ++c) {
                std::uint8_t& k = out[m * nt + std::size_t(r) * to + c];
                if (k != mask_byte(MaskState::Band)) continue;
                // Bilinear at the fine texel's centre, texel-centre convention of the coarse grid.
                double s = bilinear_reference(t, from, (c + 0.5) * from / to - 0.5,
                                              (r + 0.5) * from / to - 0.5);
                if (s >= 0.5 + near_sdf)
                    k = mask_byte(MaskState::Interior);
                else if (s <= 0.5 - near_sdf)
                    k = mask_byte(MaskState::Exterior);
            }
    }
    return out;
}

std::vector<std::uint8_t> masks_from_field(const std::vector<float>& textures, int size) {
    const std::size_t n = std::size_t(size) * size;
    if (size < 1 || textures.size() % n)
        throw Error(ErrorKind::InvalidArgument, "masks_from_field: sizes do not match");
    std::vector<std::uint8_t> out(textures.size());
    const float eps = 1e-4f; // values this close to 0 or 1 count as saturated
    for (std::size_t m = 0; m < textures.size() / n; ++m) {
        const float* t = textures.data() + m * n;
        auto inside = [&](int r, int c) {
            if (r < 0 || c < 0 || r >= size || c >= size) return false;
            float v = t[std::size_t(r) * size + c];
            return v > eps && v < 1 - eps;
        };
        for (int r = 0; r < size; ++r)
            for (int c = 0; c < size; ++c) {
                bool band = false;
                for (int dr = -1; dr <= 1 && !band; ++dr)
                    for (int dc = -1; dc <= 1 && !band; ++dc)
                        band = inside(r + dr, c + dc);
                float v = t[std::size_t(r) * size + c];
                out[m * n + std::size_t(r) * size + c] =
                    mask_byte(band        ? MaskState::Band
                              : v >= 0.5f ? MaskState::Interior
                                          : MaskState::Exterior);
            }
    }
    return out;
}

std::vector<std::uint8_t> widen_band(const std::vector<std::uint8_t>& masks, int size, int texels) {
    const std::size_t n = std::size_t(size) * size;
    if (size < 1 || masks.size() % n || texels < 0 || texels > size)
        throw Error(ErrorKind::InvalidArgument, "widen_band: sizes do not match");
    std::vector<std::uint8_t> out = masks;
    const std::uint8_t band = mask_byte(MaskState::Band);
    for (std::size_t m = 0; m < masks.size() / n; ++m) {
        const std::uint8_t* in = masks.data() + m * n;
        for (int r = 0; r < size; ++r)
            for (int c = 0; c < size; ++c) {
                if (in[std::size_t(r) * size + c] != band) continue;
                for (int y = std::max(0, r - texels); y <= std::min(size - 1, r + texels); ++y)
                    for (int x = std::max(0, c - texels); x <= std::min(size - 1, c + texels); ++x)
                        out[m * n + std::size_t(y) * size + x] = band;
            }
    }
    return out;
}

} // namespace noc

#include "noc/feedback/edit_frame.hpp"

#include "noc/inference/pack_textures.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/coverage_distance.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <cmath>

namespace noc {

RenderSettings pack_render_settings(const NocPack& pack, int render_size) {
    RenderSettings rs;
    rs.spread = static_cast<float>(pack.spread);
    // k in texels of the model's grid, as the evaluation renders.
    rs.pixels_per_texel = float(render_size) / float(pack.texture_size);
    return rs;
}

// L_rec's target on the edit grid: the glyph's own texture where the target's field agrees with
// it, the target's normalised signed distance where it does not.
std::vector<float> edit_rec_target(const NocPack& pack, const std::vector<float>& own,
                                   const std::vector<float>& target, const EditSettings& s) {
    const int E = s.grid, R = s.render_size;
    const double k = double(R) / pack.texture_size, r = pack.spread;
    std::vector<float> dist = coverage_signed_distance(target, R, R, (r + 1) * k);
    std::vector<float> out(std::size_t(E) * E);
    const double agree = s.agree_texels / (2 * r);
    for (int row = 0; row < E; ++row)
        for (int col = 0; col < E; ++col) {
            double d = bilinear_reference(dist.data(), R, (col + 0.5) * R / E - 0.5,
                                          (row + 0.5) * R / E - 0.5);
            double t = normalized_sdf(d / k, r);
            std::size_t i = std::size_t(row) * E + col;
            out[i] = std::fabs(t - own[i]) > agree ? static_cast<float>(t) : own[i];
        }
    return out;
}

std::vector<float> render_pack_glyph(Runtime& rt, const NocPack& pack, std::uint32_t glyph,
                                     int infer_size, int render_size) {
    if (glyph >= pack.glyphs.size())
        throw Error(ErrorKind::InvalidArgument,
                    "render: the pack has no glyph " + std::to_string(glyph));
    PackTextures tex(rt, {&pack}, {{0, glyph}}, infer_size, PoolBackend::Buffer);
    RenderPath path(rt);
    return path.render_slot(tex.pool(), tex.slots()[0], render_size, render_size,
                            pack_render_settings(pack, render_size));
}

std::vector<float> render_edited_texture(Runtime& rt, const NocPack& pack,
                                         const std::vector<float>& texture, const EditSettings& s) {
    TexturePool pool(rt, s.grid, PoolBackend::Buffer);
    PoolSlot slot = pool.allocate(1)[0];
    pool.write(slot, texture);
    return RenderPath(rt).render_slot(pool, slot, s.render_size, s.render_size,
                                      pack_render_settings(pack, s.render_size));
}

} // namespace noc

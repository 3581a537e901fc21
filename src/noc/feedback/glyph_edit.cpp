#include "noc/feedback/glyph_edit.hpp"

#include "noc/eval/metrics.hpp"
#include "noc/feedback/feedback_losses.hpp"
#include "noc/inference/mask_refinement.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/model/fine_tuner.hpp"
#include "noc/render/render_backward.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/coverage_distance.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace noc {

EditMode parse_edit_mode(const std::string& name) {
    if (name == "cache") return EditMode::Cache;
    if (name == "texture") return EditMode::Texture;
    throw Error(ErrorKind::InvalidArgument,
                "edit mode '" + name + "': use cache (the model) or texture (the pool's texels)");
}

void EditSettings::validate() const {
    auto fail = [](const std::string& what) {
        throw Error(ErrorKind::InvalidArgument, "edit settings: " + what);
    };
    if (iterations < 1 || iterations > 1000000) fail("iterations outside 1..1000000");
    if (!(image_weight >= 0 && image_weight <= 1e6) || !(rec_weight >= 0 && rec_weight <= 1e6))
        fail("weights must lie in 0..1e6");
    if (image_weight == 0 && rec_weight == 0) fail("the image and rec weights are both 0");
    if (!(lr >= 0 && lr <= 10)) fail("learning rate outside 0..10 (0: the default)");
    if (!(lr_final > 0 && lr_final <= 1)) fail("final learning-rate fraction outside (0, 1]");
    if (!(huber_beta > 0 && huber_beta <= 1e3)) fail("smooth L1 beta outside (0, 1000]");
    if (grid < 8 || grid > 2048) fail("grid outside 8..2048");
    if (render_size < 8 || render_size > 4096) fail("render size outside 8..4096");
    if (!(agree_texels > 0 && agree_texels <= 64)) fail("agreement outside (0, 64] texels");
    if (report_every < 1) fail("report_every < 1");
}

namespace {

RenderSettings pack_render_settings(const NocPack& pack, int render_size) {
    RenderSettings rs;
    rs.spread = static_cast<float>(pack.spread);
    // k in texels of the model's grid, as the evaluation renders.
    rs.pixels_per_texel = float(render_size) / float(pack.texture_size);
    return rs;
}

// L_rec's target on the edit grid: the glyph's own texture where the target's field agrees with
// it, the target's normalised signed distance where it does not.
std::vector<float> rec_target(const NocPack& pack, const std::vector<float>& own,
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

} // namespace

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

EditResult edit_glyph(Runtime& rt, NocPack& pack, std::uint32_t glyph,
                      const std::vector<float>& target, const EditSettings& s,
                      const std::function<void(const EditProgress&)>& progress) {
    s.validate();
    const int S = static_cast<int>(pack.texture_size), E = s.grid, R = s.render_size;
    if (glyph >= pack.glyphs.size())
        throw Error(ErrorKind::InvalidArgument, "edit: the pack has " +
                                                    std::to_string(pack.glyphs.size()) +
                                                    " glyphs, no glyph " + std::to_string(glyph));
    if (target.size() != std::size_t(R) * R)
        throw Error(ErrorKind::InvalidArgument,
                    "edit: the target holds " + std::to_string(target.size()) + " pixels, not " +
                        std::to_string(R) + "x" + std::to_string(R));
    for (float v : target)
        if (!(v >= 0.0f && v <= 1.0f))
            throw Error(ErrorKind::InvalidArgument, "edit: a target value outside [0, 1]");
    const RenderSettings rs = pack_render_settings(pack, R);
    const double lr0 = s.lr > 0 ? s.lr : 1e-2;
    auto lr = [&](int it) {
        return lr0 * std::pow(s.lr_final, double(it - 1) / std::max(1, s.iterations - 1));
    };
    EditResult result;

    // The glyph as it renders now (the texture `noc eval` infers at this grid), and L_rec's target.
    PackTextures before(rt, {&pack}, {{0, glyph}}, E, PoolBackend::Buffer);
    const PoolSlot slot = before.slots()[0];
    std::vector<float> own = before.read();
    RenderPath path(rt);
    result.psnr_before = psnr(path.render_slot(before.pool(), slot, R, R, rs), target);
    std::vector<float> rec = rec_target(pack, own, target, s);

    const std::string what = "an edit of glyph " + std::to_string(glyph);
    const std::size_t pixels = std::size_t(R) * R, texels = std::size_t(E) * E;
    cl::Buffer target_buf = upload(rt, target, what), rec_buf = upload(rt, rec, what);
    cl::Buffer image = device_buffer(rt, pixels * sizeof(float), what);
    cl::Buffer dimage = device_buffer(rt, pixels * sizeof(float), what);
    cl::Buffer dtex = device_buffer(rt, texels * sizeof(float), what);
    RenderBackward backward(rt);
    FeedbackKernels losses(rt);
    LossRows image_rows, rec_rows;

    // The objective's gradient with respect to the texels of `tex` (slot 0): the image term back
    // through the render path, then the reconstruction term added.
    auto texel_gradient = [&](const cl::Buffer& tex) {
        path.render_page(tex, 0, E, R, R, rs, image);
        losses.smooth_l1(image, target_buf, R, R, s.huber_beta, s.image_weight / double(pixels),
                         false, dimage, image_rows);
        backward.texel_gradient(tex, 0, E, R, R, rs, dimage, dtex);
        losses.smooth_l1(tex, rec_buf, E, E, s.huber_beta, s.rec_weight / double(texels), true,
                         dtex, rec_rows);
    };
    auto t0 = std::chrono::steady_clock::now();
    auto report = [&](int it) {
        bool first = it == 1;
        if (!(first || it == s.iterations || it % s.report_every == 0)) return;
        EditProgress p;
        p.iteration = it;
        p.iterations = s.iterations;
        p.image_loss = losses.sum_rows(image_rows);
        p.rec_loss = losses.sum_rows(rec_rows);
        p.loss = p.image_loss + p.rec_loss;
        p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!std::isfinite(p.loss))
            throw Error(ErrorKind::InvalidArgument, "edit diverged at iteration " +
                                                        std::to_string(it) +
                                                        " (lower the learning rate)");
        if (first) result.first_loss = p.loss;
        result.last_loss = p.loss;
        if (progress) progress(p);
    };

    if (s.mode == EditMode::Cache) {
        CacheBufferLayout layout(pack.config, static_cast<std::uint32_t>(pack.glyphs.size()));
        FineTuner tuner(rt, pack.config, {layout.gather_model(glyph, pack.params)}, E, s.adam);
        finish(rt, "preparing " + what);
        t0 = std::chrono::steady_clock::now();
        for (int it = 1; it <= s.iterations; ++it) {
            tuner.forward();
            texel_gradient(tuner.textures());
            report(it); // the loss of the parameters this step starts from
            tuner.step(dtex, lr(it));
        }
        finish(rt, what);
        result.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        layout.scatter_model(glyph, tuner.read_model(0), pack.params);
        // The mask follows the edited field: interior and exterior texels skip the network.
        std::vector<std::uint8_t> mask = masks_from_field(tuner.infer(S), S);
        std::copy(mask.begin(), mask.end(), pack.masks.begin() + std::size_t(glyph) * S * S);
        result.psnr_after = psnr(render_pack_glyph(rt, pack, glyph, E, R), target);
    } else {
        // The pool's texels themselves, edited in a copy of the slot and written back.
        const cl::Buffer& page = before.pool().buffer_page(slot.page);
        cl::Buffer tex = device_buffer(rt, texels * sizeof(float), what);
        copy_bytes(rt, page, std::size_t(slot.slot) * texels * sizeof(float), tex, 0,
                   texels * sizeof(float), what);
        cl::Buffer m = device_buffer(rt, texels * sizeof(float), what);
        cl::Buffer v = device_buffer(rt, texels * sizeof(float), what);
        fill_zero(rt, m, texels * sizeof(float), what);
        fill_zero(rt, v, texels * sizeof(float), what);
        finish(rt, "preparing " + what);
        t0 = std::chrono::steady_clock::now();
        for (int it = 1; it <= s.iterations; ++it) {
            texel_gradient(tex);
            report(it);
            losses.texel_adam(tex, m, v, dtex, static_cast<std::uint32_t>(texels), lr(it), it,
                              s.adam);
        }
        finish(rt, what);
        result.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        copy_bytes(rt, tex, 0, page, std::size_t(slot.slot) * texels * sizeof(float),
                   texels * sizeof(float), what);
        result.texture = before.read();
        result.psnr_after = psnr(path.render_slot(before.pool(), slot, R, R, rs), target);
    }
    result.seconds_per_step = result.seconds / s.iterations;
    return result;
}

} // namespace noc

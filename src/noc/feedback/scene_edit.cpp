#include "noc/feedback/scene_edit.hpp"

#include "noc/eval/metrics.hpp"
#include "noc/feedback/feedback_losses.hpp"
#include "noc/inference/mask_refinement.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/model/fine_tuner.hpp"
#include "noc/model/lr_schedule.hpp"
#include "noc/render/rasterizer_backward.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace noc {

namespace {

// RGBA8 packed (R in the low byte) to 4 floats a pixel in [0, 1].
std::vector<float> unpack_rgba(const std::vector<std::uint32_t>& frame) {
    std::vector<float> out(frame.size() * 4);
    for (std::size_t p = 0; p < frame.size(); ++p)
        for (int ch = 0; ch < 4; ++ch)
            out[p * 4 + ch] = static_cast<float>((frame[p] >> (8 * ch)) & 255u) / 255.0f;
    return out;
}

// The frame `noc scene` draws of `scene` (textures remapped to the edited glyphs) from the
// textures in `slots` of `pool`.
std::vector<std::uint32_t> draw_frame(Runtime& rt, const TexturePool& pool,
                                      const std::vector<PoolSlot>& slots, const Scene& scene,
                                      float spread) {
    Rasterizer raster(rt, PoolBackend::Buffer, FrameBackend::Buffer);
    raster.set_scene(scene, slots);
    raster.render(pool, 0.5f, spread);
    return raster.read_frame();
}

} // namespace

SceneEditResult edit_scene(Runtime& rt, NocPack& pack, const Scene& scene_in,
                           const std::vector<std::uint32_t>& target, const EditSettings& s,
                           const std::function<void(const EditProgress&)>& progress) {
    s.validate();
    if (scene_in.instances.empty())
        throw Error(ErrorKind::InvalidArgument, "scene edit: the scene has no instance");
    if (target.size() != std::size_t(scene_in.width) * scene_in.height)
        throw Error(ErrorKind::InvalidArgument,
                    "scene edit: the target frame holds " + std::to_string(target.size()) +
                        " pixels, the scene " + std::to_string(scene_in.width) + "x" +
                        std::to_string(scene_in.height));
    // The glyphs the scene draws, in glyph order, and the scene on them.
    std::map<std::uint32_t, std::uint32_t> local;
    for (const GlyphInstance& g : scene_in.instances) {
        if (g.texture >= pack.glyphs.size())
            throw Error(ErrorKind::InvalidArgument,
                        "scene edit: an instance draws glyph " + std::to_string(g.texture) +
                            " of a pack of " + std::to_string(pack.glyphs.size()));
        local.emplace(g.texture, 0);
    }
    std::vector<PackGlyphRef> refs;
    for (auto& kv : local) {
        kv.second = static_cast<std::uint32_t>(refs.size());
        refs.push_back({0, kv.first});
    }
    Scene scene = scene_in;
    for (GlyphInstance& g : scene.instances)
        g.texture = local[g.texture];
    const std::uint32_t G = static_cast<std::uint32_t>(refs.size());
    if (G > kMaxSceneEditGlyphs)
        throw Error(ErrorKind::InvalidArgument, "scene edit: the scene draws " + std::to_string(G) +
                                                    " different glyphs, more than " +
                                                    std::to_string(kMaxSceneEditGlyphs) +
                                                    " edited at once");
    const int S = static_cast<int>(pack.texture_size);
    const std::size_t texels = std::size_t(S) * S;
    const float spread = static_cast<float>(pack.spread);

    SceneEditResult result;
    result.glyphs = G;
    const std::vector<float> target_f = unpack_rgba(target);
    // The glyphs as the pack renders them now: the frame before, and L_rec's target.
    const PackTextures before(rt, {&pack}, refs, 0, PoolBackend::Buffer);
    const std::vector<float> own = before.read();
    result.psnr_before =
        psnr(unpack_rgba(draw_frame(rt, before.pool(), before.slots(), scene, spread)), target_f);

    RasterizerBackward backward(rt);
    backward.set_scene(scene, G);
    backward.set_target(target_f);
    FeedbackKernels losses(rt);
    LossRows rec_rows;
    const std::string what = "an edit of a scene of " + std::to_string(G) + " glyphs";
    cl::Buffer rec = upload(rt, own, what);
    cl::Buffer dtex = device_buffer(rt, G * texels * sizeof(float), what);
    const double scale = s.image_weight / double(std::size_t(scene.width) * scene.height);
    const LrSchedule schedule = s.schedule(true);
    auto lr = [&](int it) { return schedule.at(it - 1); }; // steps count from 1 here
    auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    double backward_s = 0;
    // The objective's gradient at the texels of `tex`: the frame back through the rasterizer,
    // L_rec added; reports progress.
    auto texel_gradient = [&](const cl::Buffer& tex, int it) {
        EditProgress p;
        p.image_loss = backward.loss_gradient(tex, S, dtex, s.huber_beta, scale, 0.5f, spread);
        backward_s += backward.last_seconds();
        losses.smooth_l1(tex, rec, S, G * S, s.huber_beta, s.rec_weight / double(texels), true,
                         dtex, rec_rows);
        p.rec_loss = losses.sum_rows(rec_rows) / G;
        p.loss = p.image_loss + p.rec_loss;
        if (!std::isfinite(p.loss))
            throw Error(ErrorKind::InvalidArgument, "scene edit diverged at iteration " +
                                                        std::to_string(it) +
                                                        " (lower the learning rate)");
        if (it == 1) result.first_loss = p.loss;
        result.last_loss = p.loss;
        if (progress && (it == 1 || it == s.iterations || it % s.report_every == 0)) {
            p.iteration = it;
            p.iterations = s.iterations;
            p.glyphs = G;
            p.elapsed_s = elapsed();
            progress(p);
        }
    };

    if (s.mode == EditMode::Cache) {
        CacheBufferLayout layout(pack.config, static_cast<std::uint32_t>(pack.glyphs.size()));
        std::vector<std::vector<float>> models;
        for (const PackGlyphRef& r : refs)
            models.push_back(layout.gather_model(r.glyph, pack.params));
        FineTuner tuner(rt, pack.config, models, S, s.adam);
        // The texels the edit may move: the glyphs' bands, widened. Outside them each texture
        // keeps the values batch-fused inference writes, so the frame the loop sees is the one
        // the pack renders (the network far from the outline is unconstrained).
        std::vector<std::uint8_t> masks;
        for (const PackGlyphRef& r : refs)
            masks.insert(masks.end(), pack.masks.begin() + std::size_t(r.glyph) * texels,
                         pack.masks.begin() + std::size_t(r.glyph + 1) * texels);
        const std::vector<std::uint8_t> free_texels = widen_band(masks, S, s.scene_band_texels);
        cl::Buffer free_buf = upload(rt, free_texels, what);
        const std::uint32_t n = static_cast<std::uint32_t>(G * texels);
        finish(rt, "preparing " + what);
        t0 = std::chrono::steady_clock::now();
        for (int it = 1; it <= s.iterations; ++it) {
            tuner.forward();
            losses.mask_texels(tuner.textures(), free_buf, n, false);
            texel_gradient(tuner.textures(), it);
            losses.mask_texels(dtex, free_buf, n, true);
            tuner.step(dtex, lr(it));
        }
        tuner.forward();
        losses.mask_texels(tuner.textures(), free_buf, n, false);
        const std::vector<float> field = tuner.read_textures();
        result.seconds = elapsed();
        // The masks follow the edited field.
        const std::vector<std::uint8_t> edited = masks_from_field(field, S);
        for (std::uint32_t g = 0; g < G; ++g) {
            layout.scatter_model(refs[g].glyph, tuner.read_model(g), pack.params);
            std::copy(edited.begin() + g * texels, edited.begin() + (g + 1) * texels,
                      pack.masks.begin() + std::size_t(refs[g].glyph) * texels);
        }
        const PackTextures after(rt, {&pack}, refs, 0, PoolBackend::Buffer);
        result.frame = draw_frame(rt, after.pool(), after.slots(), scene, spread);
    } else {
        cl::Buffer tex = upload(rt, own, what);
        const std::size_t bytes = G * texels * sizeof(float);
        AdamMoments moments(rt, G * texels, s.adam, what);
        finish(rt, "preparing " + what);
        t0 = std::chrono::steady_clock::now();
        for (int it = 1; it <= s.iterations; ++it) {
            texel_gradient(tex, it);
            losses.texel_adam(tex, moments, dtex, static_cast<std::uint32_t>(G * texels), lr(it));
        }
        result.seconds = elapsed();
        // The edited texels in a pool, drawn as the renderer draws.
        TexturePool pool(rt, S, PoolBackend::Buffer);
        std::vector<PoolSlot> slots = pool.allocate(G);
        copy_bytes(rt, tex, 0, pool.buffer_page(0), 0, bytes, what);
        result.frame = draw_frame(rt, pool, slots, scene, spread);
    }
    result.seconds_per_step = result.seconds / s.iterations;
    result.backward_seconds_per_step = backward_s / s.iterations;
    result.psnr_after = psnr(unpack_rgba(result.frame), target_f);
    return result;
}

} // namespace noc

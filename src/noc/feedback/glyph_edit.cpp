#include "noc/feedback/glyph_edit.hpp"

#include "noc/eval/metrics.hpp"
#include "noc/feedback/feedback_losses.hpp"
#include "noc/inference/mask_refinement.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/model/fine_tuner.hpp"
#include "noc/model/lr_schedule.hpp"
#include "noc/render/render_backward.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace noc {

namespace {
// Targets and fields are coverage or normalised SDF: NaN and values outside [0, 1] are refused.
void check_unit_range(const std::vector<float>& values, const char* what) {
    for (float v : values)
        if (!(v >= 0.0f && v <= 1.0f))
            throw Error(ErrorKind::InvalidArgument,
                        std::string("edit: a ") + what + " value outside [0, 1]");
}
} // namespace

std::uint32_t find_edit_glyph(const NocPack& pack, char32_t codepoint, long glyph_index,
                              const std::string& pack_label) {
    std::uint32_t glyph = 0;
    auto wanted = [&](const PackGlyph& g) {
        return glyph_index >= 0 ? g.glyph_index == glyph_index : g.codepoint == codepoint;
    };
    while (glyph < pack.glyphs.size() && !wanted(pack.glyphs[glyph]))
        ++glyph;
    if (glyph == pack.glyphs.size()) {
        char label[16];
        std::snprintf(label, sizeof label, "U+%04X", static_cast<unsigned>(codepoint));
        const std::string what =
            glyph_index >= 0 ? "glyph " + std::to_string(glyph_index) : std::string(label);
        throw Error(ErrorKind::MissingGlyph, pack_label + ": the pack has no " + what);
    }
    return glyph;
}

EditResult edit_glyph(Runtime& rt, NocPack& pack, std::uint32_t glyph,
                      const std::vector<float>& target, const EditSettings& s,
                      const std::function<void(const EditProgress&)>& progress) {
    EditBatchResult b = edit_glyphs(rt, pack, {EditTarget{glyph, target, {}}}, s, progress);
    EditResult r;
    r.psnr_before = b.psnr_before[0];
    r.psnr_after = b.psnr_after[0];
    r.seconds = b.seconds;
    r.seconds_per_step = b.seconds_per_step;
    r.first_loss = b.first_loss;
    r.last_loss = b.last_loss;
    r.texture = std::move(b.textures);
    return r;
}

EditBatchResult edit_glyphs(Runtime& rt, NocPack& pack, const std::vector<EditTarget>& targets,
                            const EditSettings& s,
                            const std::function<void(const EditProgress&)>& progress) {
    s.validate();
    const int S = static_cast<int>(pack.texture_size), E = s.grid, R = s.render_size;
    const std::uint32_t G = static_cast<std::uint32_t>(targets.size());
    const std::size_t pixels = std::size_t(R) * R, texels = std::size_t(E) * E;
    if (G == 0 || G > 65536)
        throw Error(ErrorKind::InvalidArgument,
                    "edit: 1 to 65536 glyphs at once, not " + std::to_string(G));
    std::vector<bool> seen(pack.glyphs.size(), false);
    for (const EditTarget& t : targets) {
        if (t.glyph >= pack.glyphs.size())
            throw Error(ErrorKind::InvalidArgument,
                        "edit: the pack has " + std::to_string(pack.glyphs.size()) +
                            " glyphs, no glyph " + std::to_string(t.glyph));
        if (seen[t.glyph])
            throw Error(ErrorKind::InvalidArgument,
                        "edit: glyph " + std::to_string(t.glyph) + " is edited twice");
        seen[t.glyph] = true;
        if (t.image.size() != pixels)
            throw Error(ErrorKind::InvalidArgument,
                        "edit: the target holds " + std::to_string(t.image.size()) +
                            " pixels, not " + std::to_string(R) + "x" + std::to_string(R));
        check_unit_range(t.image, "target");
        if (!t.field.empty() && t.field.size() != texels)
            throw Error(ErrorKind::InvalidArgument,
                        "edit: a target field of " + std::to_string(t.field.size()) +
                            " values for a grid of " + std::to_string(E) + "x" + std::to_string(E));
        check_unit_range(t.field, "field");
    }
    const RenderSettings rs = pack_render_settings(pack, R);
    const LrSchedule schedule = s.schedule(false);
    auto lr = [&](int it) { return schedule.at(it - 1); }; // steps count from 1 here
    EditBatchResult result;
    RenderPath path(rt);

    // The glyphs as they render now (the textures `noc eval` infers at this grid), and L_rec's
    // targets.
    std::vector<PackGlyphRef> refs;
    for (const EditTarget& t : targets)
        refs.push_back({0, t.glyph});
    PackTextures before(rt, {&pack}, refs, E, PoolBackend::Buffer);
    std::vector<float> own = before.read(), images, rec;
    images.reserve(G * pixels);
    rec.reserve(G * texels);
    for (std::uint32_t g = 0; g < G; ++g) {
        const EditTarget& t = targets[g];
        images.insert(images.end(), t.image.begin(), t.image.end());
        std::vector<float> mine(own.begin() + g * texels, own.begin() + (g + 1) * texels);
        std::vector<float> field =
            t.field.empty() ? edit_rec_target(pack, mine, t.image, s) : t.field;
        rec.insert(rec.end(), field.begin(), field.end());
        result.psnr_before.push_back(
            psnr(path.render_slot(before.pool(), before.slots()[g], R, R, rs), t.image));
    }

    // The field the edit aims at on the pack's grid: the anchor of L_rec there, and the source of
    // the edited masks.
    std::vector<float> aimed(G * std::size_t(S) * S);
    for (std::uint32_t g = 0; g < G; ++g)
        for (int r = 0; r < S; ++r)
            for (int c = 0; c < S; ++c)
                aimed[(g * std::size_t(S) + r) * S + c] = static_cast<float>(bilinear_reference(
                    rec.data() + g * texels, E, (c + 0.5) * E / S - 0.5, (r + 0.5) * E / S - 0.5));

    const std::string what = "an edit of " + std::to_string(G) + " glyphs";
    cl::Buffer target_buf = upload(rt, images, what), rec_buf = upload(rt, rec, what);
    cl::Buffer image = device_buffer(rt, G * pixels * sizeof(float), what);
    cl::Buffer dimage = device_buffer(rt, G * pixels * sizeof(float), what);
    cl::Buffer dtex = device_buffer(rt, G * texels * sizeof(float), what);
    RenderBackward backward(rt);
    FeedbackKernels losses(rt);
    LossRows image_rows, rec_rows, anchor_rows;

    // The objective's gradient with respect to the texels of `tex` (G textures from slot 0): the
    // image term back through the render path, then the reconstruction term added. Each loss is
    // a mean over its glyph's pixels or texels.
    auto texel_gradient = [&](const cl::Buffer& tex) {
        path.render_page(tex, 0, E, R, R, rs, image, G);
        losses.smooth_l1(image, target_buf, R, G * R, s.huber_beta, s.image_weight / double(pixels),
                         false, dimage, image_rows);
        backward.texel_gradient(tex, 0, E, R, R, rs, dimage, dtex, G);
        losses.smooth_l1(tex, rec_buf, E, G * E, s.huber_beta, s.rec_weight / double(texels), true,
                         dtex, rec_rows);
    };
    auto t0 = std::chrono::steady_clock::now();
    auto report = [&](int it) {
        bool first = it == 1;
        if (!(first || it == s.iterations || it % s.report_every == 0)) return;
        EditProgress p;
        p.iteration = it;
        p.iterations = s.iterations;
        p.glyphs = G;
        p.image_loss = losses.sum_rows(image_rows) / G;
        p.rec_loss = losses.sum_rows(rec_rows) / G;
        if (anchor_rows.rows) p.anchor_loss = losses.sum_rows(anchor_rows) / G;
        p.loss = p.image_loss + p.rec_loss + p.anchor_loss;
        p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!std::isfinite(p.loss))
            throw Error(ErrorKind::InvalidArgument, "edit diverged at iteration " +
                                                        std::to_string(it) +
                                                        " (lower the learning rate)");
        if (first) result.first_loss = p.loss;
        result.last_loss = p.loss;
        if (progress) progress(p);
    };
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };

    if (s.mode == EditMode::Cache) {
        CacheBufferLayout layout(pack.config, static_cast<std::uint32_t>(pack.glyphs.size()));
        std::vector<std::vector<float>> models;
        for (const EditTarget& t : targets)
            models.push_back(layout.gather_model(t.glyph, pack.params));
        FineTuner tuner(rt, pack.config, models, E, s.adam);
        const std::size_t anchors = G * std::size_t(S) * S;
        cl::Buffer anchor_target = upload(rt, aimed, what);
        cl::Buffer anchor_tex = device_buffer(rt, anchors * sizeof(float), what);
        cl::Buffer danchor = device_buffer(rt, anchors * sizeof(float), what);
        finish(rt, "preparing " + what);
        t0 = std::chrono::steady_clock::now();
        for (int it = 1; it <= s.iterations; ++it) {
            tuner.forward();
            texel_gradient(tuner.textures());
            if (s.anchor_weight > 0) {
                tuner.infer_into(S, anchor_tex);
                losses.smooth_l1(anchor_tex, anchor_target, S, G * S, s.huber_beta,
                                 s.anchor_weight / double(S * S), false, danchor, anchor_rows);
                tuner.accumulate(danchor, S);
            }
            report(it); // the loss of the parameters this step starts from
            tuner.accumulate(dtex, E);
            tuner.apply(lr(it));
        }
        finish(rt, what);
        result.seconds = elapsed();
        // The masks follow the edit: interior and exterior texels skip the network, so a stale
        // mask would hide it. They come from the field the edit aimed at, not from the network,
        // which is unconstrained far from any outline.
        std::vector<std::uint8_t> masks = masks_from_field(aimed, S);
        const std::size_t n = std::size_t(S) * S;
        for (std::uint32_t g = 0; g < G; ++g) {
            layout.scatter_model(targets[g].glyph, tuner.read_model(g), pack.params);
            std::copy(masks.begin() + g * n, masks.begin() + (g + 1) * n,
                      pack.masks.begin() + std::size_t(targets[g].glyph) * n);
        }
        PackTextures after(rt, {&pack}, refs, E, PoolBackend::Buffer);
        for (std::uint32_t g = 0; g < G; ++g)
            result.psnr_after.push_back(
                psnr(path.render_slot(after.pool(), after.slots()[g], R, R, rs), targets[g].image));
    } else {
        // The pool's texels themselves, edited in a copy of the slots and written back.
        cl::Buffer tex = device_buffer(rt, G * texels * sizeof(float), what);
        const std::size_t bytes = texels * sizeof(float);
        for (std::uint32_t g = 0; g < G; ++g) {
            PoolSlot sl = before.slots()[g];
            copy_bytes(rt, before.pool().buffer_page(sl.page), sl.slot * bytes, tex, g * bytes,
                       bytes, what);
        }
        AdamMoments moments(rt, G * texels, s.adam, what);
        finish(rt, "preparing " + what);
        t0 = std::chrono::steady_clock::now();
        for (int it = 1; it <= s.iterations; ++it) {
            texel_gradient(tex);
            report(it);
            losses.texel_adam(tex, moments, dtex, static_cast<std::uint32_t>(G * texels), lr(it));
        }
        finish(rt, what);
        result.seconds = elapsed();
        for (std::uint32_t g = 0; g < G; ++g) {
            PoolSlot sl = before.slots()[g];
            copy_bytes(rt, tex, g * bytes, before.pool().buffer_page(sl.page), sl.slot * bytes,
                       bytes, what);
            result.psnr_after.push_back(
                psnr(path.render_slot(before.pool(), sl, R, R, rs), targets[g].image));
        }
        result.textures = before.read();
    }
    result.seconds_per_step = result.seconds / s.iterations;
    return result;
}

} // namespace noc

#include "noc/feedback/edit_settings.hpp"

#include "noc/runtime/errors.hpp"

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
    if (!(anchor_weight >= 0 && anchor_weight <= 1e6)) fail("anchor weight outside 0..1e6");
    if (image_weight == 0 && rec_weight == 0) fail("the image and rec weights are both 0");
    if (!(lr >= 0 && lr <= 10)) fail("learning rate outside 0..10 (0: the default)");
    if (!(lr_final > 0 && lr_final <= 1)) fail("final learning-rate fraction outside (0, 1]");
    if (!(huber_beta > 0 && huber_beta <= 1e3)) fail("smooth L1 beta outside (0, 1000]");
    if (grid < 8 || grid > 2048) fail("grid outside 8..2048");
    if (render_size < 8 || render_size > 4096) fail("render size outside 8..4096");
    if (!(agree_texels > 0 && agree_texels <= 64)) fail("agreement outside (0, 64] texels");
    if (scene_band_texels < 0 || scene_band_texels > 64) fail("scene band outside 0..64 texels");
    if (report_every < 1) fail("report_every < 1");
}

LrSchedule EditSettings::schedule(bool scene) const {
    return LrSchedule::smooth(lr > 0  ? lr
                              : scene ? kSceneEditLr
                                      : kGlyphEditLr,
                              lr_final, iterations);
}

} // namespace noc

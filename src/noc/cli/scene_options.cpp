#include "noc/cli/scene_options.hpp"

#include "noc/cli/options.hpp"
#include "noc/image/image_io.hpp"

namespace noc::cli {

void add_scene_options(CLI::App& app, SceneOptions& o, bool styles) {
    o.options = {
        add_int(app, "--instances", o.instances, 0, 1 << 24, "glyph instances in the scene"),
        add_long(app, "--seed", o.seed, 0, 0x7FFFFFFF, "the scene's random seed", "S"),
        add_int(app, "--min-size", o.min_size, 1, 4096, "the smallest instance, in pixels", "PX"),
        add_int(app, "--max-size", o.max_size, 1, 4096, "the largest instance, in pixels", "PX"),
        add_int(app, "--width", o.width, 1, 16384, "the frame's width", "PX"),
        add_int(app, "--height", o.height, 1, 16384, "the frame's height", "PX"),
        app.add_flag("--no-rotation", o.no_rotation, "every instance upright")};
    add_effect_options(app, o.effects, true);
    if (!styles) {
        app.remove_option(o.effects.style_option);
        o.effects.style_option = nullptr;
    }
    for (CLI::Option* e : {o.effects.outline_option, o.effects.glow_option, o.effects.shadow_option,
                           o.effects.style_option})
        if (e) o.options.push_back(e);
}

const CLI::Option* first_scene_option(const SceneOptions& o) {
    for (const CLI::Option* opt : o.options)
        if (given(opt)) return opt;
    return nullptr;
}

SceneSettings scene_settings(const SceneOptions& o) {
    // The frame must be one the image writer writes (image/image_io.hpp): refused before work.
    const std::size_t values = std::size_t(o.width) * std::size_t(o.height) * 4;
    if (values > kMaxImageValues)
        fail("--width " + std::to_string(o.width) + " --height " + std::to_string(o.height) +
             ": a frame of " + std::to_string(std::size_t(o.width) * std::size_t(o.height)) +
             " pixels is more than an image holds (" + std::to_string(kMaxImageValues / 4) +
             " RGBA pixels, 8192x8192)");
    SceneSettings s;
    s.instances = static_cast<std::uint32_t>(o.instances);
    s.seed = static_cast<std::uint64_t>(o.seed);
    s.min_size = static_cast<float>(o.min_size);
    s.max_size = static_cast<float>(o.max_size);
    s.width = o.width;
    s.height = o.height;
    s.rotate = !o.no_rotation;
    return s;
}

Scene scene_from_options(const SceneOptions& o, std::uint32_t glyphs) {
    return scene_from_options(o, glyphs, read_style_options(o.effects));
}

Scene scene_from_options(const SceneOptions& o, std::uint32_t glyphs,
                         std::vector<StyleGraph> styles) {
    Scene sc = generate_scene(scene_settings(o), glyphs);
    parse_effect_options(o.effects, sc.effects);
    sc.styles = std::move(styles);
    for (std::size_t i = 0; !sc.styles.empty() && i < sc.instances.size(); ++i)
        sc.instances[i].style = static_cast<std::uint32_t>(i % sc.styles.size());
    return sc;
}

} // namespace noc::cli

#pragma once
// The options that describe a generated benchmark scene, shared by `noc scene` and
// `noc edit --scene` (the same options give the same instances).
#include "noc/cli/style_options.hpp"
#include "noc/render/scene.hpp"

#include <CLI/CLI.hpp>

#include <vector>

namespace noc::cli {

// --instances --seed --min-size --max-size --width --height --no-rotation and the effects
// (--outline --glow --shadow); defaults: 5,000 instances, seed 1, 8..64 px, 1920×1080.
struct SceneOptions {
    int instances = 5000, min_size = 8, max_size = 64, width = 1920, height = 1080;
    long seed = 1;
    bool no_rotation = false;
    EffectOptions effects;
    std::vector<CLI::Option*> options; // all of the above, to tell whether any was given
};
// `styles`: with --style FILE... (noc scene; edit feedback has no gradient through them).
void add_scene_options(CLI::App& app, SceneOptions& options, bool styles = false);

// The first scene option on the command line, or null.
const CLI::Option* first_scene_option(const SceneOptions& options);
// The settings from those options.
SceneSettings scene_settings(const SceneOptions& options);
// The scene of `glyphs` glyphs those settings generate, with the options' effects or styles
// (instance i draws style i mod their count).
Scene scene_from_options(const SceneOptions& options, std::uint32_t glyphs);
// The same with the styles already read (read_style_options), so that their files are known
// before the outputs are reserved.
Scene scene_from_options(const SceneOptions& options, std::uint32_t glyphs,
                         std::vector<StyleGraph> styles);

} // namespace noc::cli

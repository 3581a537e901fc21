#pragma once
// The options that describe a generated benchmark scene, shared by `noc scene` and
// `noc edit --scene` (the same options give the same instances).
#include "noc/render/scene.hpp"

#include <set>
#include <string>

namespace noc::cli {

class Args;

// --instances --seed --min-size --max-size --width --height and the effects (--outline --glow
// --shadow), all taking a value; and the flag --no-rotation.
const std::set<std::string>& scene_value_options();
constexpr const char* kNoRotation = "--no-rotation";

// The settings from those options (defaults: 5,000 instances, seed 1, 8..64 px, 1920×1080).
SceneSettings scene_settings(const Args& args);
// The scene of `glyphs` glyphs those settings generate, with the options' effects.
Scene scene_from_options(const Args& args, std::uint32_t glyphs);

} // namespace noc::cli

#include "noc/cli/scene_options.hpp"

#include "noc/cli/args.hpp"
#include "noc/cli/style_options.hpp"

namespace noc::cli {

const std::set<std::string>& scene_value_options() {
    static const std::set<std::string> names = {"--instances", "--seed",  "--min-size",
                                                "--max-size",  "--width", "--height",
                                                "--outline",   "--glow",  "--shadow"};
    return names;
}

SceneSettings scene_settings(const Args& args) {
    SceneSettings s;
    s.instances = static_cast<std::uint32_t>(args.get_int("--instances", 5000, 0, 1 << 24));
    s.seed = static_cast<std::uint64_t>(args.get_int("--seed", 1, 0, 0x7FFFFFFF));
    s.min_size = static_cast<float>(args.get_int("--min-size", 8, 1, 4096));
    s.max_size = static_cast<float>(args.get_int("--max-size", 64, 1, 4096));
    s.width = static_cast<int>(args.get_int("--width", 1920, 1, 16384));
    s.height = static_cast<int>(args.get_int("--height", 1080, 1, 16384));
    s.rotate = !args.flag(kNoRotation);
    return s;
}

Scene scene_from_options(const Args& args, std::uint32_t glyphs) {
    Scene sc = generate_scene(scene_settings(args), glyphs);
    parse_effect_options(args, sc.effects);
    return sc;
}

} // namespace noc::cli

#pragma once
// Colours and effects as the command line spells them.
#include "noc/render/effect_style.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace noc::cli {

// --outline, --glow and --shadow as typed, and whether each was given.
struct EffectOptions {
    std::string outline, glow, shadow;
    CLI::Option *outline_option = nullptr, *glow_option = nullptr, *shadow_option = nullptr;
};
void add_effect_options(CLI::App& app, EffectOptions& options);

// "#RRGGBB", "#RRGGBBAA" or "r,g,b[,a]" with components in [0, 1]; throws InvalidArgument
// naming `what` (the option).
void parse_color(const std::string& s, float out[4], const char* what);
// `numbers` to `numbers + optional` comma-separated numbers into `values`, then an optional
// colour: "1.5,#000000", "2,-1,0.5,#00000099".
void parse_effect(const std::string& s, int numbers, int optional, float* values, float color[4],
                  const char* what);
// --outline WIDTH[,#color], --glow RADIUS[,#color], --shadow DX,DY[,SOFT][,#color].
void parse_effect_options(const EffectOptions& options, EffectStyle& effects);

} // namespace noc::cli

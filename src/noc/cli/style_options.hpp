#pragma once
// Colours and effects as the command line spells them.
#include "noc/cli/output_set.hpp"
#include "noc/render/effect_style.hpp"
#include "noc/style/style_graph.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace noc::cli {

// --outline, --glow and --shadow as typed, and whether each was given; or --style FILE (style
// graphs in JSON, docs/style-graphs.md), which excludes them.
struct EffectOptions {
    std::string outline, glow, shadow;
    std::vector<std::string> styles;
    CLI::Option *outline_option = nullptr, *glow_option = nullptr, *shadow_option = nullptr,
                *style_option = nullptr;
};
// `many_styles`: --style may repeat (the instances of a scene take the styles in turn).
void add_effect_options(CLI::App& app, EffectOptions& options, bool many_styles = false);

// "#RRGGBB", "#RRGGBBAA" or "r,g,b[,a]" with components in [0, 1]; throws InvalidArgument
// naming `what` (the option).
void parse_color(const std::string& s, float out[4], const char* what);
// `numbers` to `numbers + optional` comma-separated numbers into `values`, then an optional
// colour: "1.5,#000000", "2,-1,0.5,#00000099".
void parse_effect(const std::string& s, int numbers, int optional, float* values, float color[4],
                  const char* what);
// --outline WIDTH[,#color], --glow RADIUS[,#color], --shadow DX,DY[,SOFT][,#color].
void parse_effect_options(const EffectOptions& options, EffectStyle& effects);
// The --style files read (none when not given); fails when the effects are given too.
std::vector<StyleGraph> read_style_options(const EffectOptions& options);
// The files those styles were read from: each --style file and the images it names (inputs an
// output must not overwrite).
std::vector<NamedFile> style_inputs(const EffectOptions& options,
                                    const std::vector<StyleGraph>& styles);

} // namespace noc::cli

#include "noc/cli/style_options.hpp"

#include "noc/cli/options.hpp"
#include "noc/style/style_codegen.hpp"
#include "noc/style/style_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace noc::cli {

// "#RRGGBB", "#RRGGBBAA" or "r,g,b[,a]" with components in [0, 1].
void parse_color(const std::string& s, float out[4], const char* what) {
    auto bad = [&] { fail(std::string(what) + " '" + s + "': expected #RRGGBB[AA] or r,g,b[,a]"); };
    out[3] = 1.0f;
    if (!s.empty() && s[0] == '#') {
        if (s.size() != 7 && s.size() != 9) bad();
        for (std::size_t i = 1; i < s.size(); ++i)
            if (!std::isxdigit(static_cast<unsigned char>(s[i]))) bad();
        for (std::size_t c = 0; c < (s.size() - 1) / 2; ++c)
            out[c] = static_cast<float>(std::stoul(s.substr(1 + 2 * c, 2), nullptr, 16)) / 255.0f;
        return;
    }
    // Three or four comma-separated numbers, each taken whole (no trailing characters).
    std::vector<std::string> parts;
    for (std::size_t at = 0;;) {
        std::size_t comma = s.find(',', at);
        parts.push_back(s.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    if (parts.size() < 3 || parts.size() > 4) bad();
    for (std::size_t c = 0; c < parts.size(); ++c) {
        char* end = nullptr;
        float v = std::strtof(parts[c].c_str(), &end);
        if (parts[c].empty() || *end != '\0' || !(v >= 0 && v <= 1)) bad();
        out[c] = v;
    }
}

// Comma-separated numbers, then an optional colour from the first '#' on: "1.5,#000000",
// "2,-1,0.5,#000000C0".
void parse_effect(const std::string& s, int numbers, int optional, float* values, float color[4],
                  const char* what) {
    auto bad = [&] {
        fail(std::string(what) + " '" + s + "': expected " + std::to_string(numbers) +
             (optional ? " to " + std::to_string(numbers + optional) : "") +
             " numbers, then an optional #RRGGBB[AA]");
    };
    std::size_t hash = s.find('#');
    std::string head = s.substr(0, hash), tail = hash == std::string::npos ? "" : s.substr(hash);
    if (!head.empty() && head.back() == ',') head.pop_back();
    std::vector<float> v;
    std::size_t at = 0;
    while (at <= head.size() && !head.empty()) {
        std::size_t comma = head.find(',', at);
        std::string tok =
            head.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        char* end = nullptr;
        float x = std::strtof(tok.c_str(), &end);
        if (tok.empty() || *end != '\0' || !std::isfinite(x)) bad();
        v.push_back(x);
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    if (v.size() < std::size_t(numbers) || v.size() > std::size_t(numbers + optional)) bad();
    std::copy(v.begin(), v.end(), values);
    if (!tail.empty()) parse_color(tail, color, what);
}

void add_effect_options(CLI::App& app, EffectOptions& o, bool many_styles) {
    o.style_option =
        app.add_option("--style", o.styles,
                       many_styles ? "style graphs in JSON (repeat: the instances take them in "
                                     "turn); not with --outline, --glow or --shadow"
                                   : "a style graph in JSON (docs/style-graphs.md); not with "
                                     "--outline, --glow or --shadow")
            ->type_name("FILE");
    if (!many_styles) o.style_option->expected(1);
    o.outline_option = app.add_option("--outline", o.outline,
                                      "an outline of WIDTH pixels "
                                      "(default colour black)")
                           ->type_name("PX[,#color]");
    o.glow_option = app.add_option("--glow", o.glow,
                                   "a glow of RADIUS pixels (default colour "
                                   "white)")
                        ->type_name("PX[,#color]");
    o.shadow_option = app.add_option("--shadow", o.shadow,
                                     "a drop shadow offset by DX, DY "
                                     "pixels, SOFT pixels soft (default black at 60 %)")
                          ->type_name("DX,DY[,SOFT][,#color]");
}

void parse_effect_options(const EffectOptions& o, EffectStyle& fx) {
    if (given(o.outline_option))
        parse_effect(o.outline, 1, 0, &fx.outline_width, fx.outline_color,
                     "--outline WIDTH[,#color]");
    if (given(o.glow_option))
        parse_effect(o.glow, 1, 0, &fx.glow_radius, fx.glow_color, "--glow RADIUS[,#color]");
    if (given(o.shadow_option)) {
        float v[3] = {0, 0, 0};
        fx.shadow_color[3] = 0.6f; // a default shadow: black at 60 %
        parse_effect(o.shadow, 2, 1, v, fx.shadow_color, "--shadow DX,DY[,SOFT][,#color]");
        fx.shadow_offset[0] = v[0], fx.shadow_offset[1] = v[1], fx.shadow_softness = v[2];
    }
    fx.validate();
}

std::vector<StyleGraph> read_style_options(const EffectOptions& o) {
    std::vector<StyleGraph> out;
    if (!given(o.style_option)) return out;
    for (const CLI::Option* e : {o.outline_option, o.glow_option, o.shadow_option})
        if (given(e))
            fail("--style and " + e->get_name() +
                 " exclude each other: put the effect "
                 "in the style graph");
    for (const std::string& f : o.styles)
        out.push_back(read_style_file(f));
    // Each file is bounded when read; the scene builds them as one program.
    if (out.size() > 1)
        check_style_code_size(out, "the " + std::to_string(out.size()) + " --style graphs");
    return out;
}

std::vector<NamedFile> style_inputs(const EffectOptions& o, const std::vector<StyleGraph>& styles) {
    std::vector<NamedFile> files;
    for (const std::string& f : o.styles)
        files.push_back({"--style", f});
    for (std::size_t i = 0; i < styles.size(); ++i)
        for (const StyleImage& im : styles[i].images)
            files.push_back(
                {"--style " + (i < o.styles.size() ? o.styles[i] : styles[i].name) + "'s image",
                 im.path});
    return files;
}

} // namespace noc::cli

#pragma once
// A real-time text scene (docs/design.md, "Real-time renderer"): glyph instances with a
// texture, a 2D transform, a depth and a colour in a frame (1920×1080 by default), and the
// seeded generator of benchmark scenes.
#include "noc/export/noc_base_export.h"
#include "noc/render/effect_style.hpp"
#include "noc/style/style_graph.hpp"

#include <cstdint>
#include <vector>

namespace noc {

struct NOC_BASE_EXPORT GlyphInstance {
    std::uint32_t texture = 0;     // index into the scene's textures (a model / pool slot)
    float x = 0, y = 0;            // centre of the texture square on screen, pixels (y down)
    float size = 64;               // on-screen side of the texture square, pixels
    float rotation = 0;            // radians, clockwise on screen
    float depth = 0;               // larger is farther; nearer instances cover farther ones
    float color[4] = {1, 1, 1, 1}; // straight RGBA in [0, 1]
    std::uint32_t style = 0;       // index into the scene's styles (when it has any)
    float em_texels = 56;          // texels per em of its glyph (style lengths in em)
};

struct NOC_BASE_EXPORT Scene {
    int width = 1920, height = 1080;
    float background[4] = {0, 0, 0, 1}; // straight RGBA
    std::vector<GlyphInstance> instances;
    // One of the two: the fixed effects, or style graphs (instance i draws styles[style]). With
    // styles, the effects must be none.
    EffectStyle effects;
    std::vector<StyleGraph> styles;
    // The empty border of the glyphs' textures in texels (their packs' margin): how far a style's
    // shadow may move the glyph.
    float margin = 4;
};

struct NOC_BASE_EXPORT SceneSettings {
    std::uint32_t instances = 5000;
    std::uint64_t seed = 1;
    float min_size = 8, max_size = 64; // on-screen size, log-uniform (game UI, labels, numbers)
    bool rotate = true;                // uniform rotations when true
    int width = 1920, height = 1080;
};

// Random textures of [0, textures), positions anywhere in the frame (instances may hang over
// its edges), sizes log-uniform, rotations and depths uniform, opaque random colours.
NOC_BASE_EXPORT Scene generate_scene(const SceneSettings& settings, std::uint32_t textures);

} // namespace noc

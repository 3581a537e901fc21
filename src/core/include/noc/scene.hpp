#pragma once
// A real-time text scene (SPEC §5): glyph instances with a texture, a 2D transform, a depth and
// a colour in a frame (1920×1080 by default), and the seeded generator of benchmark scenes.
#include <cstdint>
#include <vector>

namespace noc {

struct GlyphInstance {
    std::uint32_t texture = 0;     // index into the scene's textures (a model / pool slot)
    float x = 0, y = 0;            // centre of the texture square on screen, pixels (y down)
    float size = 64;               // on-screen side of the texture square, pixels
    float rotation = 0;            // radians, clockwise on screen
    float depth = 0;               // larger is farther; nearer instances cover farther ones
    float color[4] = {1, 1, 1, 1}; // straight RGBA in [0, 1]
};

// Procedural effects drawn from each instance's SDF, one style for the whole scene (a text
// run, a label layer). Per instance, back to front: drop shadow, glow, outline, then the fill
// in the instance's colour, composited "over" each other and then over what lies behind.
// Sizes are output pixels, so effects look alike on glyphs whose textures have different
// scales (the glyph fit). Each instance turns them into its own texels and clamps them to what
// its SDF holds: the SDF is clamped at r = 4 texels (SPEC §2) and the glyph fit leaves a
// 4-texel margin, so outlines reach at most 3 texels, glows 3.5, shadow offsets 4.
struct EffectStyle {
    float outline_width = 0;               // pixels outside the outline; 0 = none
    float outline_color[4] = {0, 0, 0, 1}; // straight RGBA
    float glow_radius = 0;                 // pixels; opacity (1 - distance / radius)^2 outside
    float glow_color[4] = {1, 1, 1, 1};
    float shadow_offset[2] = {0, 0};      // pixels, right and down in the instance's frame
    float shadow_softness = 0;            // pixels of the shadow's edge ramp (at least one)
    float shadow_color[4] = {0, 0, 0, 0}; // alpha 0 = no shadow
    bool any() const { return outline_width > 0 || glow_radius > 0 || shadow_color[3] > 0; }
    // Throws InvalidArgument for negative, non-finite or absurd (> 1024 px) sizes or colours
    // outside [0, 1].
    void validate() const;
};

struct Scene {
    int width = 1920, height = 1080;
    float background[4] = {0, 0, 0, 1}; // straight RGBA
    std::vector<GlyphInstance> instances;
    EffectStyle effects;
};

struct SceneSettings {
    std::uint32_t instances = 5000;
    std::uint64_t seed = 1;
    float min_size = 8, max_size = 64; // on-screen size, log-uniform (game UI, labels, numbers)
    bool rotate = true;                // uniform rotations when true
    int width = 1920, height = 1080;
};

// Random textures of [0, textures), positions anywhere in the frame (instances may hang over
// its edges), sizes log-uniform, rotations and depths uniform, opaque random colours.
Scene generate_scene(const SceneSettings& settings, std::uint32_t textures);

} // namespace noc

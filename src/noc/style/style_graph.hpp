#pragma once
// Style graphs (docs/design.md, "Style graphs"): how a glyph instance is drawn from its SDF, as
// layers composited back to front, each a chain of nodes. A chain starts from the instance's
// colour at full coverage; a fill source replaces the colour, a band multiplies the coverage, an
// edge ramp mixes a colour ramp along the signed distance into the colour, a bevel lights it from
// the SDF's gradient; the layer then blends onto the layers below it with its blend mode and
// opacity, and the instance's result goes "over" the frame. A layer with no band is the glyph's
// fill. The rasterizer compiles a scene's graphs into OpenCL C (style_codegen.hpp); the C++
// twin is style_reference.hpp. style_file.hpp reads them from JSON.
#include "noc/export/noc_base_export.h"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

// Lengths are output pixels or ems of the font (an instance knows its texels per em).
enum class StyleUnit { Pixels, Em };
struct NOC_BASE_EXPORT StyleLength {
    float value = 0;
    StyleUnit unit = StyleUnit::Pixels;
};

// A colour ramp: stops in increasing position, straight RGBA; piecewise linear, clamped at the
// ends.
struct NOC_BASE_EXPORT ColorStop {
    float position = 0;
    float color[4] = {0, 0, 0, 1};
};

// An RGBA image a fill samples (straight RGBA floats in [0, 1], top row first).
struct NOC_BASE_EXPORT StyleImage {
    std::string name; // the file it came from, for messages
    std::string path; // that file as read (relative to the style file's folder): an input
    int width = 0, height = 0;
    std::vector<float> rgba;
};

enum class NodeKind {
    // Fill sources (the colour)
    Solid,
    LinearGradient,
    RadialGradient,
    ValueNoise,
    GradientNoise,
    Checker,
    Image,
    // Distance bands (the coverage)
    Fill,
    Outline,
    OuterGlow,
    InnerGlow,
    DropShadow,
    InnerShadow,
    // Colour along the distance, and light
    EdgeRamp,
    Bevel,
};
NOC_BASE_EXPORT const char* node_kind_name(NodeKind kind); // as the JSON spells it
NOC_BASE_EXPORT bool is_fill_source(NodeKind kind);
NOC_BASE_EXPORT bool is_band(NodeKind kind);

// Where fill sources take their point: the glyph's texture square (u right, v down, both in
// [0, 1]) or the frame (pixels, y down). The node's transform then maps it: q = R(rotation) *
// (p * scale) + offset.
enum class FillSpace { Glyph, Screen };

struct NOC_BASE_EXPORT StyleNode {
    NodeKind kind = NodeKind::Solid;
    std::string label; // "layer 2, node 1 (outline)", for messages
    // Solid: color. Checker: color and color2.
    float color[4] = {1, 1, 1, 1};
    float color2[4] = {0, 0, 0, 1};
    // Gradients and noise: the ramp over t in [0, 1]. EdgeRamp: over the signed distance
    // (positive inside) in `width`'s unit.
    std::vector<ColorStop> stops;
    // Fill sources: the point transform.
    FillSpace space = FillSpace::Glyph;
    float scale[2] = {1, 1}, offset[2] = {0, 0};
    float rotation = 0;     // degrees, clockwise on screen
    std::uint32_t seed = 0; // noise
    int image = -1;         // Image: index into StyleGraph::images
    // Outline: its width; glows: radius; shadows: edge softness; bevel: its depth inside the
    // edge; EdgeRamp: the unit of the stops' positions (value unused).
    StyleLength width;
    StyleLength shift[2]; // shadows: offset right and down
    // Bevel: light direction (x right, y down, z towards the viewer; normalised on use),
    // ambient and specular strength, shininess exponent.
    float light[3] = {-1, -1, 1};
    float ambient = 0.3f, specular = 0.5f, shininess = 16;
};

enum class BlendMode { Over, Multiply, Screen, Add };
NOC_BASE_EXPORT const char* blend_mode_name(BlendMode mode);

struct NOC_BASE_EXPORT StyleLayer {
    std::vector<StyleNode> nodes;
    BlendMode blend = BlendMode::Over;
    float opacity = 1;
};

// Limits of what a graph may hold: style files are untrusted input.
constexpr int kMaxStyleLayers = 32;
constexpr int kMaxLayerNodes = 16;
constexpr int kMaxColorStops = 16;
constexpr int kMaxStyleImages = 8;
constexpr int kMaxStyleImageSide = 4096;
constexpr float kMaxStylePixels = 1024; // lengths in pixels
constexpr float kMaxStyleEms = 16;      // lengths in ems

struct NOC_BASE_EXPORT StyleGraph {
    std::string name; // the file, for messages
    std::vector<StyleLayer> layers;
    std::vector<StyleImage> images;
    bool empty() const { return layers.empty(); }
    // Throws InvalidArgument naming the node (with the graph's name) for values out of range:
    // counts past the limits above, lengths negative or too long, colours outside [0, 1], stops
    // out of order, an image index without an image, a non-finite number.
    void validate() const;
};

} // namespace noc

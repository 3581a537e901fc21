#pragma once
// The ranges of a bevel's lighting terms (StyleNode::ambient, specular, shininess): what
// StyleGraph::validate accepts and what the style schema (style_file.hpp) tells editors.
namespace noc {

constexpr float kMaxBevelAmbient = 1;
constexpr float kMaxBevelSpecular = 4;
constexpr float kMinBevelShininess = 1;
constexpr float kMaxBevelShininess = 512;

} // namespace noc

#pragma once
// Internal to style files (not installed): JSON parsed with nlohmann/json, refusing nesting past
// kMaxJsonDepth and duplicate keys (nlohmann keeps the last one silently) as the parser meets
// them, so hostile input costs neither memory nor time and no key is lost.
#include <nlohmann/json.hpp>

#include <string>

namespace noc {

// The schema nests eight containers deep (a stop's colour).
constexpr int kMaxJsonDepth = 16;

// The document of `text`; throws InvalidArgument naming `name` (with the byte for syntax errors).
nlohmann::json parse_bounded_json(const std::string& text, const std::string& name);

} // namespace noc

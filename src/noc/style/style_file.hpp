#pragma once
// Style files: a style graph (style_graph.hpp) written as JSON, with the images its fills name
// (docs/style-graphs.md has the schema). The files are untrusted input: every mistake is one
// noc::Error naming the file and the place in it, and sizes and counts are bounded before
// anything is built from them.
#include "noc/export/noc_api_export.h"
#include "noc/style/style_graph.hpp"

#include <cstddef>
#include <string>

namespace noc {

// The largest style file read (bytes); larger ones are refused before parsing.
constexpr std::size_t kMaxStyleFileBytes = std::size_t{1} << 20;

// Reads a style graph from a JSON file; images named by the file are read relative to the file's
// folder. Throws FileNotFound when the file does not exist, InvalidArgument for its content (the
// graph is validated), and an image's error kind for an image that cannot be read.
NOC_API_EXPORT StyleGraph read_style_file(const std::string& path);
// The same from JSON text; `name` names it in errors (and becomes the graph's name), `base_dir` is
// where relative image paths start (empty: the current folder).
NOC_API_EXPORT StyleGraph parse_style(const std::string& json_text, const std::string& name,
                                      const std::string& base_dir);

} // namespace noc

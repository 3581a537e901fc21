#pragma once
// Packs named on the command line, and the font file a pack was baked from.
#include "noc/pack/nocpack.hpp"

#include <string>
#include <vector>

namespace noc::cli {

// Reads every pack; throws naming the file when two disagree on the model or texture size.
std::vector<NocPack> read_packs(const std::vector<std::string>& paths);

// The font of a pack for shaping: a file `name` with .ttf/.otf/.ttc beside the pack, else in
// the source tree's fonts/; throws FileNotFound asking for --font.
std::string find_font(const std::string& pack_path, const std::string& name);

} // namespace noc::cli

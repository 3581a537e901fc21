#pragma once
// Packs named on the command line (their fonts: pipeline/pack_font.hpp).
#include "noc/pack/nocpack.hpp"

#include <string>
#include <vector>

namespace noc::cli {

// Reads every pack; throws naming the file when two disagree on the model or texture size.
std::vector<NocPack> read_packs(const std::vector<std::string>& paths);

} // namespace noc::cli

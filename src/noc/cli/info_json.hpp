#pragma once
// `noc info --json`: a pack described as one JSON object, for programs (keys: docs in README's
// "noc info --json" paragraph). Absent parts (no font identity, no training settings) are
// absent keys, never nulls.
#include "noc/pack/nocpack.hpp"

#include <string>

namespace noc::cli {

std::string pack_info_json(const std::string& path, const NocPack& pack);

} // namespace noc::cli

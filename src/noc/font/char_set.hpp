#pragma once
// Character sets as users write them (the CLI's --chars): UTF-8 text where "X-Y" (a hyphen between
// two characters) means the inclusive range; a hyphen at either end is literal. Duplicates are
// dropped, first occurrence kept.
#include "noc/export/noc_base_export.h"

#include <string>
#include <vector>

namespace noc {

NOC_BASE_EXPORT std::vector<char32_t>
decode_utf8(const std::string& text);                // throws on malformed UTF-8
NOC_BASE_EXPORT std::string encode_utf8(char32_t c); // one code point's bytes
NOC_BASE_EXPORT std::vector<char32_t> parse_char_set(const std::string& spec);

} // namespace noc

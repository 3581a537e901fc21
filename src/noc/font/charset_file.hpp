#pragma once
// Character sets in msdf-atlas-gen's charset syntax (`noc bake --charset FILE`), so a charset
// written for it works here: items separated by commas, semicolons or white space, each one of
//   'A'        one character (UTF-8; escapes \0 \n \r \s (space) \t, any other \c is c)
//   "text"     every character of the string (same escapes)
//   65  0x41   a code point, decimal or hexadecimal
//   [a, b]     the inclusive range between two of the above single forms
// msdf-atlas-gen's @include "file" is not supported (refused with a clear error). Duplicates
// are dropped, first occurrence kept; surrogates and code points past U+10FFFF are refused, and
// so are ranges past kMaxCharsetRange and files naming more than kMaxCharsetChars characters.
#include "noc/export/noc_base_export.h"

#include <cstddef>
#include <string>
#include <vector>

namespace noc {

constexpr std::size_t kMaxCharsetFileBytes = std::size_t{1} << 20; // 1 MiB
// A [a, b] range spans at most this many code points, as a --chars range does (parse_char_set).
constexpr std::size_t kMaxCharsetRange = 65536;
// The items of one file name at most this many characters, duplicates and each range's code
// points counted: every Unicode scalar value fits with room to spare, and no file of
// kMaxCharsetFileBytes parses for longer than that many insertions.
constexpr std::size_t kMaxCharsetChars = 0x110000;

// `label` names the text in errors (the file), which also give line and column.
NOC_BASE_EXPORT std::vector<char32_t> parse_charset(const std::string& text,
                                                    const std::string& label);
// Reads and parses a file of at most kMaxCharsetFileBytes.
NOC_BASE_EXPORT std::vector<char32_t> read_charset_file(const std::string& path);

} // namespace noc

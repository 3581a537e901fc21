#pragma once
// Checks and escapes for strings that come from files (pack names, notes): what may be used as a
// file name, and how such a string is printed so it cannot drive a terminal.
#include "noc/export/noc_base_export.h"

#include <string>

namespace noc {

// Valid UTF-8 without control characters (C0, DEL, C1).
NOC_BASE_EXPORT bool is_plain_text(const std::string& s);
// Plain text that names one file: not empty, not "." or "..", no '/' or '\', at most 255 bytes.
NOC_BASE_EXPORT bool is_single_path_component(const std::string& s);
// `s` with every control character and every byte of invalid UTF-8 written as \xNN, every
// bidirectional formatting character (U+061C, U+200E/F, U+202A-E, U+2066-9) as \uNNNN (and a
// backslash as \\), for messages and listings.
NOC_BASE_EXPORT std::string printable(const std::string& s);

} // namespace noc

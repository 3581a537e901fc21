#pragma once
// SHA-256 of a font file's bytes (OpenSSL's libcrypto): the identity a pack records, so that a
// different font under the same name is refused.
#include "noc/export/noc_font_export.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace noc {

using Sha256 = std::array<std::uint8_t, 32>;

NOC_FONT_EXPORT Sha256 sha256(const std::uint8_t* data, std::size_t size);
NOC_FONT_EXPORT std::string sha256_hex(const Sha256& digest); // 64 lowercase hex digits

} // namespace noc

// libFuzzer target: character-set text (`--chars`) either parses or raises noc::Error, and a
// parsed set is bounded and holds each character once.
#include "noc/font/char_set.hpp"
#include "noc/runtime/errors.hpp"

#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 4096) return 0;
    std::string text(reinterpret_cast<const char*>(data), size);
    try {
        std::vector<char32_t> set = noc::parse_char_set(text);
        std::set<char32_t> unique(set.begin(), set.end());
        if (unique.size() != set.size()) std::abort(); // duplicates must be dropped
        for (char32_t c : set)
            if (c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) std::abort();
    } catch (const noc::Error&) {
    }
    return 0;
}

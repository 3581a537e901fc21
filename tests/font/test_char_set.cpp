#include "noc/font/char_set.hpp"

#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

using namespace noc;

TEST_CASE("the chars option accepts UTF-8 and ranges", "[font][char_set]") {
    CHECK(parse_char_set("A-C") == std::vector<char32_t>{U'A', U'B', U'C'});
    CHECK(parse_char_set("A-Za-z0-9").size() == 62);
    CHECK(parse_char_set("-ab-") == std::vector<char32_t>{U'-', U'a', U'b'}); // literal hyphens
    CHECK(parse_char_set("-ab") == std::vector<char32_t>{U'-', U'a', U'b'});
    CHECK(parse_char_set("é漢字") == std::vector<char32_t>{0xE9, 0x6F22, 0x5B57});
    CHECK(parse_char_set("α-γ") == std::vector<char32_t>{0x3B1, 0x3B2, 0x3B3});
    CHECK(parse_char_set("aab") == std::vector<char32_t>{U'a', U'b'}); // duplicates dropped
    CHECK(parse_char_set("😀") == std::vector<char32_t>{0x1F600});
}

TEST_CASE("the chars option rejects malformed input", "[cli][errors]") {
    CHECK_THROWS_AS(parse_char_set("\xC3"), noc::Error);         // truncated
    CHECK_THROWS_AS(parse_char_set("\xC0\x80"), noc::Error);     // overlong
    CHECK_THROWS_AS(parse_char_set("\xED\xA0\x80"), noc::Error); // surrogate
    CHECK_THROWS_AS(parse_char_set("z-a"), noc::Error);
}

TEST_CASE("a range across the surrogates holds scalar values only", "[font][char_set]") {
    // Found by fuzz_char_set: U+D7FF-U+E000 once yielded the 2,048 surrogate code points.
    std::vector<char32_t> set = parse_char_set("\xED\x9F\xBF-\xEE\x80\x80");
    CHECK(set == std::vector<char32_t>{0xD7FF, 0xE000});
}

TEST_CASE("encode_utf8 round-trips through decode_utf8", "[font][char_set]") {
    for (char32_t c : {U'A', U'\u00E9', U'\u20AC', U'\u6C38', U'\U0001F600', U'\U0010FFFF'}) {
        const std::string s = noc::encode_utf8(c);
        CHECK(s.size() == (c < 0x80 ? 1u : c < 0x800 ? 2u : c < 0x10000 ? 3u : 4u));
        CHECK(noc::decode_utf8(s) == std::vector<char32_t>{c});
    }
}

// Strings from files: what counts as plain text and as one path component, and how the rest is
// printed.
#include "noc/runtime/text_checks.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

using namespace noc;

TEST_CASE("plain text is valid UTF-8 without control characters", "[runtime][text]") {
    CHECK(is_plain_text(""));
    CHECK(is_plain_text("Arimo-Regular"));
    CHECK(is_plain_text("Noto Sans CJK \xE6\x97\xA5\xE6\x9C\xAC")); // 日本
    CHECK_FALSE(is_plain_text("bad\x1b[31m"));                      // ESC
    CHECK_FALSE(is_plain_text(std::string("nul\0here", 8)));
    CHECK_FALSE(is_plain_text("del\x7f"));
    CHECK_FALSE(is_plain_text("c1\xC2\x9B"));   // U+009B, a C1 control (CSI)
    CHECK_FALSE(is_plain_text("\xC3\x28"));     // broken sequence
    CHECK_FALSE(is_plain_text("\xED\xA0\x80")); // a surrogate
    CHECK_FALSE(is_plain_text("\xC0\xAF"));     // overlong '/'
}

TEST_CASE("a path component names one file", "[runtime][text]") {
    CHECK(is_single_path_component("Arimo-Regular"));
    CHECK(is_single_path_component("My Font 2"));
    CHECK_FALSE(is_single_path_component(""));
    CHECK_FALSE(is_single_path_component("."));
    CHECK_FALSE(is_single_path_component(".."));
    CHECK_FALSE(is_single_path_component("../../victim"));
    CHECK_FALSE(is_single_path_component("/etc/passwd"));
    CHECK_FALSE(is_single_path_component("a\\b"));
    CHECK_FALSE(is_single_path_component(std::string(256, 'x')));
    CHECK(is_single_path_component(std::string(255, 'x')));
}

TEST_CASE("printable escapes control bytes and broken UTF-8", "[runtime][text]") {
    CHECK(printable("plain \xE6\x97\xA5") == "plain \xE6\x97\xA5");
    CHECK(printable("esc\x1b[2J") == "esc\\x1B[2J");
    CHECK(printable(std::string("a\0b", 3)) == "a\\x00b");
    CHECK(printable("back\\slash") == "back\\\\slash");
    CHECK(printable("\xC3\x28") == "\\xC3(");
}

// Unicode's bidirectional formatting characters (UAX #9: ALM, LRM, RLM, the embeddings and
// overrides U+202A-202E, the isolates U+2066-2069) reorder a terminal's line; the code points
// beside each range are ordinary text and stay as they are.
TEST_CASE("printable escapes every bidi control and nothing beside them", "[runtime][text]") {
    const std::vector<std::pair<std::string, std::string>> escaped = {
        {"\xD8\x9C", "\\u061C"},     {"\xE2\x80\x8E", "\\u200E"}, {"\xE2\x80\x8F", "\\u200F"},
        {"\xE2\x80\xAA", "\\u202A"}, {"\xE2\x80\xAE", "\\u202E"}, {"\xE2\x81\xA6", "\\u2066"},
        {"\xE2\x81\xA7", "\\u2067"}, {"\xE2\x81\xA8", "\\u2068"}, {"\xE2\x81\xA9", "\\u2069"}};
    for (const auto& e : escaped)
        CHECK(printable("a" + e.first + "b") == "a" + e.second + "b");
    // U+2029 (paragraph separator), U+202F (narrow no-break space), U+2065 (unassigned) and
    // U+206A (deprecated, not a bidi control) pass through.
    for (const char* plain : {"\xE2\x80\xA9", "\xE2\x80\xAF", "\xE2\x81\xA5", "\xE2\x81\xAA"})
        CHECK(printable(plain) == plain);
}

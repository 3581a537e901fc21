// Strings from files: what counts as plain text and as one path component, and how the rest is
// printed.
#include "noc/runtime/text_checks.hpp"

#include <catch2/catch.hpp>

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

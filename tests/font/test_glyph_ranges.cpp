#include "noc/font/glyph_ranges.hpp"

#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

using namespace noc;

TEST_CASE("glyph index lists and ranges", "[font][glyph_ranges]") {
    using V = std::vector<std::uint32_t>;
    CHECK(parse_glyph_ranges("3-6") == V{3, 4, 5, 6});
    CHECK(parse_glyph_ranges("7,3-4, 9") == V{7, 3, 4, 9});
    CHECK(parse_glyph_ranges("5,4-6,5") == V{5, 4, 6}); // duplicates dropped, first kept
    CHECK(parse_glyph_ranges("0") == V{0});
    CHECK(parse_glyph_ranges("65535") == V{65535});
    CHECK(parse_glyph_ranges("0-65535").size() == kMaxBakeGlyphs);
}

TEST_CASE("bad glyph index lists are refused naming the item", "[font][glyph_ranges]") {
    auto refused = [](const std::string& spec, const std::string& mentions) {
        INFO("--glyphs " << spec);
        try {
            parse_glyph_ranges(spec);
            FAIL_CHECK("no error");
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::InvalidArgument);
            CHECK_THAT(std::string(e.what()), Catch::Contains(mentions));
        }
    };
    refused("", "empty item");
    refused("1,,2", "empty item");
    refused("6-3", "'6-3' ends before it starts");
    refused("a", "'a' is not a glyph index");
    refused("-3", "'-3' is not a glyph index");
    refused("3-", "'3-' is not a glyph index");
    refused("1-2-3", "'1-2-3' is not a glyph index");
    refused("65536", "glyph index 65536 exceeds 65535");
    refused("99999999999", "is not a glyph index");
}

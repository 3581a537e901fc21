#include "support/assertions.hpp"

#include "noc/font/charset_file.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace noc;
namespace fs = std::filesystem;

namespace {

std::vector<char32_t> parse(const std::string& text) {
    return parse_charset(text, "set.txt");
}

// The error parse_charset gives for `text`: InvalidArgument, naming set.txt and `mentions`.
void check_refused(const std::string& text, const std::string& mentions) {
    INFO("charset: " << text.substr(0, 80) << (text.size() > 80 ? "..." : ""));
    try {
        parse(text);
        FAIL_CHECK("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::InvalidArgument);
        CHECK_THAT(std::string(e.what()),
                   Catch::StartsWith("set.txt:") && Catch::Contains(mentions));
    }
}

} // namespace

TEST_CASE("charset files in msdf-atlas-gen's syntax", "[font][charset]") {
    using V = std::vector<char32_t>;
    CHECK(parse("'A'") == V{U'A'});
    CHECK(parse("\"abc\"") == V{U'a', U'b', U'c'});
    CHECK(parse("65, 0x42 0X43;0x6a") == V{U'A', U'B', U'C', U'j'});
    CHECK(parse("['a', 'c']") == V{U'a', U'b', U'c'});
    CHECK(parse("[0x30,0x32] [ 65 ; 'B' ]") == V{U'0', U'1', U'2', U'A', U'B'});
    CHECK(parse("'é', \"漢字\", 0x1F600") == V{0xE9, 0x6F22, 0x5B57, 0x1F600});
    // Escapes: \s is a space, \' \" \\ themselves; a string's escapes are the same.
    CHECK(parse("'\\s' '\\'' '\\\\' \"\\\"\\t\"") == V{U' ', U'\'', U'\\', U'"', U'\t'});
    CHECK(parse("'\\n'") == V{U'\n'});
    // Duplicates dropped, first occurrence kept; separators and new lines anywhere.
    CHECK(parse("'b'\n'a',\r\n'b' ['a','c']") == V{U'b', U'a', U'c'});
    CHECK(parse("\xEF\xBB\xBF'x'") == V{U'x'}); // a UTF-8 byte order mark
    CHECK(parse(" , ;\n").empty());
    CHECK(parse("0x10FFFF") == V{0x10FFFF});
    CHECK(parse("00065") == V{U'A'});
    // A range across the surrogates holds scalar values only.
    CHECK(parse("[0xD7FF, 0xE000]") == V{0xD7FF, 0xE000});
    // The largest range; U+0000 is no character.
    CHECK(parse("[0, 0xFFFF]").size() == 0x10000 - 0x800 - 1);
    CHECK(parse("[0x10000, 0x1FFFF]").size() == 0x10000);
}

TEST_CASE("charset ranges and the characters listed are bounded", "[font][charset][limits]") {
    // A range spans at most 65536 code points, as a --chars range does.
    check_refused("'A', [0, 0x10000]",
                  "set.txt:1:6: charset: range of 65537 code points, at most 65536");
    check_refused("[0, 1114111]", "range of 1114112 code points");
    // Ranges (and duplicates) count towards the bound on the characters one file lists: 17 of
    // the largest ranges fit, the 18th is refused where it stands, before it is expanded.
    std::string ranges;
    for (int i = 0; i < 17; ++i)
        ranges += "[0x10000, 0x1FFFF]\n";
    CHECK(parse(ranges).size() == 0x10000);
    check_refused(ranges + "[0x10000, 0x1FFFF]",
                  "set.txt:18:1: charset: more than 1114112 characters listed");
    check_refused(ranges + "\"AB\"", "set.txt:18:1: charset: more than 1114112 characters");
    // A file of the largest size made of whole-Unicode ranges (87,381 of them) is refused at
    // its first one, not expanded for hours.
    std::string hostile;
    for (int i = 0; i < 87381; ++i)
        hostile += "[0,1114111]\n";
    REQUIRE(hostile.size() <= kMaxCharsetFileBytes);
    check_refused(hostile, "set.txt:1:1: charset: range of 1114112 code points, at most 65536");
    // And so is one of the largest ranges repeated (all duplicates after the first).
    std::string repeated;
    while (repeated.size() + 20 <= kMaxCharsetFileBytes)
        repeated += "[0x10000, 0x1FFFF]\n";
    check_refused(repeated, "set.txt:18:1: charset: more than 1114112 characters listed");
}

TEST_CASE("malformed charset files give one error with line and column", "[font][charset]") {
    check_refused("'A'\n  'BC'", "set.txt:2:3: charset: a '...' literal holds exactly one");
    check_refused("''", "exactly one character");
    check_refused("'A", "set.txt:1:1: charset: unterminated ' literal");
    check_refused("\"abc", "unterminated \" literal");
    check_refused("'A''B'", "set.txt:1:4: charset: items must be separated");
    check_refused("65 0x", "'0x' is not a decimal or 0x hexadecimal code point");
    check_refused("12ab", "'12ab' is not a decimal");
    check_refused("0x110000", "not a Unicode scalar value");
    check_refused("0xD800", "not a Unicode scalar value");
    check_refused("99999999999999999999", "past U+10FFFF");
    check_refused("['c', 'a']", "set.txt:1:1: charset: range ends before it starts");
    check_refused("['a' 'c']", "expected , in a range");
    check_refused("['a', 'c'", "expected ] closing the range");
    check_refused("['a', \"c\"]", "a range end is a 'c' character or a code point");
    check_refused("[\"ab\", 'c']", "a range end");
    check_refused("@include \"other.txt\"", "@include and other annotations are not supported");
    check_refused("A", "unexpected character 'A'");
    check_refused("'\xC3'", "malformed UTF-8");
    check_refused(std::string(kMaxCharsetFileBytes + 1, ' '), "larger than");
}

TEST_CASE("charset files are read whole, and bounded", "[font][charset]") {
    fs::path d = fs::temp_directory_path() / "noc-charset-tests";
    fs::remove_all(d);
    fs::create_directories(d);
    { std::ofstream(d / "ok.txt") << "['A', 'C'], 0x61\n\"xy\"\n"; }
    CHECK(read_charset_file((d / "ok.txt").string()) ==
          std::vector<char32_t>{U'A', U'B', U'C', U'a', U'x', U'y'});
    CHECK(test::error_kind_of([&] { read_charset_file((d / "absent.txt").string()); }) ==
          ErrorKind::FileNotFound);
    CHECK_THROWS_WITH(read_charset_file(d.string()), Catch::Contains("not a regular file"));
    fs::resize_file(d / "ok.txt", kMaxCharsetFileBytes + 1);
    CHECK_THROWS_WITH(read_charset_file((d / "ok.txt").string()), Catch::Contains("larger than"));
    { std::ofstream(d / "bad.txt") << "'A'\n'B' C"; }
    CHECK_THROWS_WITH(read_charset_file((d / "bad.txt").string()),
                      Catch::Contains("bad.txt:2:5: charset: unexpected character 'C'"));
}

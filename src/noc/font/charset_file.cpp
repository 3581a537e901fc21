#include "noc/font/charset_file.hpp"

#include "noc/font/char_set.hpp"
#include "noc/runtime/bounded_file.hpp"
#include "noc/runtime/errors.hpp"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>

namespace noc {

namespace {

class CharsetParser {
  public:
    CharsetParser(const std::string& text, const std::string& label) : s_(text), label_(label) {}

    std::vector<char32_t> parse() {
        if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3; // UTF-8 byte order mark
        bool need_separator = false;
        while (true) {
            bool separated = skip_separators();
            if (i_ >= s_.size()) break;
            if (need_separator && !separated) fail("items must be separated by , ; or spaces");
            item();
            need_separator = true;
        }
        return std::move(out_);
    }

  private:
    const std::string& s_;
    const std::string& label_;
    std::size_t i_ = 0;
    std::vector<char32_t> out_;
    std::set<char32_t> seen_;

    [[noreturn]] void fail(const std::string& what) const {
        std::size_t line = 1, col = 1;
        for (std::size_t k = 0; k < i_ && k < s_.size(); ++k, ++col)
            if (s_[k] == '\n') ++line, col = 0;
        throw Error(ErrorKind::InvalidArgument, label_ + ":" + std::to_string(line) + ":" +
                                                    std::to_string(col) + ": charset: " + what);
    }
    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
    bool skip_space() {
        std::size_t from = i_;
        while (i_ < s_.size() && is_space(s_[i_]))
            ++i_;
        return i_ != from;
    }
    bool skip_separators() {
        std::size_t from = i_;
        while (i_ < s_.size() && (is_space(s_[i_]) || s_[i_] == ',' || s_[i_] == ';'))
            ++i_;
        return i_ != from;
    }
    // Characters the items named so far, duplicates included: each item's count is checked
    // against kMaxCharsetChars before they are added, so a file of many large (or repeated)
    // ranges is refused at the item that passes the bound instead of expanded for hours.
    std::size_t listed_ = 0;
    void count(std::size_t n, std::size_t at) {
        if (n > kMaxCharsetChars - listed_) {
            i_ = at;
            fail("more than " + std::to_string(kMaxCharsetChars) +
                 " characters listed (ranges and duplicates counted)");
        }
        listed_ += n;
    }
    void add(char32_t c) {
        if (c == 0) return; // U+0000 is no character to bake (and 0 means "none" to glyph sets)
        if (seen_.insert(c).second) out_.push_back(c);
    }

    // The characters of a quoted literal starting at the opening quote.
    std::vector<char32_t> quoted(char quote) {
        const std::size_t start = i_++;
        std::string bytes;
        while (true) {
            if (i_ >= s_.size()) {
                i_ = start;
                fail(std::string("unterminated ") + quote + " literal");
            }
            char c = s_[i_++];
            if (c == quote) break;
            if (c == '\\') {
                if (i_ >= s_.size()) continue; // reported as unterminated
                char e = s_[i_++];
                switch (e) {
                case '0':
                    c = '\0';
                    break;
                case 'n':
                case 'N':
                    c = '\n';
                    break;
                case 'r':
                case 'R':
                    c = '\r';
                    break;
                case 's':
                case 'S':
                    c = ' ';
                    break;
                case 't':
                case 'T':
                    c = '\t';
                    break;
                default:
                    c = e; // \\ \' \" and any other character stand for themselves
                }
            }
            bytes += c;
        }
        try {
            return decode_utf8(bytes);
        } catch (const Error& e) {
            i_ = start;
            fail(e.what());
        }
    }

    char32_t number() {
        const std::size_t start = i_;
        while (i_ < s_.size() &&
               (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
            ++i_;
        std::string word = s_.substr(start, i_ - start);
        bool hex = word.size() > 2 && word[0] == '0' && (word[1] == 'x' || word[1] == 'X');
        std::string digits = hex ? word.substr(2) : word;
        const char* allowed = hex ? "0123456789abcdefABCDEF" : "0123456789";
        if (digits.empty() || digits.find_first_not_of(allowed) != std::string::npos) {
            i_ = start;
            fail("'" + word + "' is not a decimal or 0x hexadecimal code point");
        }
        std::size_t keep = digits.find_first_not_of('0');
        if (keep == std::string::npos) return 0;
        if (digits.size() - keep > 8) {
            i_ = start;
            fail(word + " is past U+10FFFF");
        }
        unsigned long v = std::stoul(digits, nullptr, hex ? 16 : 10);
        check_scalar(v, start, word);
        return static_cast<char32_t>(v);
    }

    void check_scalar(unsigned long v, std::size_t at, const std::string& what) {
        if (v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF)) {
            i_ = at;
            fail(what + " is not a Unicode scalar value");
        }
    }

    // A range end: one quoted character or a number.
    char32_t single() {
        if (i_ >= s_.size()) fail("a range needs two ends");
        if (s_[i_] == '\'') {
            std::size_t at = i_;
            std::vector<char32_t> cs = quoted('\'');
            if (cs.size() != 1) {
                i_ = at;
                fail("a '...' literal holds exactly one character");
            }
            return cs[0];
        }
        if (std::isdigit(static_cast<unsigned char>(s_[i_]))) return number();
        fail("a range end is a 'c' character or a code point");
    }

    void item() {
        const char c = s_[i_];
        const std::size_t start = i_;
        if (c == '\'') {
            std::size_t at = i_;
            std::vector<char32_t> cs = quoted('\'');
            if (cs.size() != 1) {
                i_ = at;
                fail("a '...' literal holds exactly one character (use \"...\" for several)");
            }
            count(1, start);
            add(cs[0]);
        } else if (c == '"') {
            std::vector<char32_t> cs = quoted('"');
            count(cs.size(), start);
            for (char32_t ch : cs)
                add(ch);
        } else if (std::isdigit(static_cast<unsigned char>(c))) {
            char32_t cp = number();
            count(1, start);
            add(cp);
        } else if (c == '[') {
            const std::size_t at = i_++;
            skip_space();
            char32_t a = single();
            skip_space();
            if (i_ >= s_.size() || (s_[i_] != ',' && s_[i_] != ';')) fail("expected , in a range");
            ++i_;
            skip_space();
            char32_t b = single();
            skip_space();
            if (i_ >= s_.size() || s_[i_] != ']') fail("expected ] closing the range");
            ++i_;
            if (b < a) {
                i_ = at;
                fail("range ends before it starts");
            }
            // As --chars bounds its ranges (parse_char_set).
            if (b - a >= kMaxCharsetRange) {
                i_ = at;
                fail("range of " + std::to_string(std::uint64_t{b} - a + 1) +
                     " code points, at most " + std::to_string(kMaxCharsetRange) + " allowed");
            }
            count(b - a + 1, at);
            for (char32_t ch = a; ch <= b; ++ch)
                if (ch < 0xD800 || ch > 0xDFFF) add(ch); // a range may span the surrogates
        } else if (c == '@') {
            fail("@include and other annotations are not supported; list the characters");
        } else {
            fail(std::string("unexpected character '") +
                 (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F
                      ? std::string(1, c)
                      : "\\x" + std::to_string(static_cast<unsigned char>(c))) +
                 "'");
        }
    }
};

} // namespace

std::vector<char32_t> parse_charset(const std::string& text, const std::string& label) {
    if (text.size() > kMaxCharsetFileBytes)
        throw Error(ErrorKind::InvalidArgument, label + ": charset larger than " +
                                                    std::to_string(kMaxCharsetFileBytes) +
                                                    " bytes");
    return CharsetParser(text, label).parse();
}

std::vector<char32_t> read_charset_file(const std::string& path) {
    return parse_charset(read_bounded_file(path, kMaxCharsetFileBytes, "charset file"), path);
}

} // namespace noc

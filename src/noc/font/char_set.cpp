#include "noc/font/char_set.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <set>

namespace noc {

std::string encode_utf8(char32_t c) {
    std::string s;
    if (c < 0x80) {
        s += static_cast<char>(c);
    } else if (c < 0x800) {
        s += static_cast<char>(0xC0 | (c >> 6));
        s += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        s += static_cast<char>(0xE0 | (c >> 12));
        s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        s += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        s += static_cast<char>(0xF0 | (c >> 18));
        s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        s += static_cast<char>(0x80 | (c & 0x3F));
    }
    return s;
}

std::vector<char32_t> decode_utf8(const std::string& s) {
    std::vector<char32_t> out;
    std::size_t i = 0;
    auto bad = [&](const char* why) {
        throw Error(ErrorKind::InvalidArgument,
                    std::string("malformed UTF-8 at byte ") + std::to_string(i) + ": " + why);
    };
    while (i < s.size()) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (len == 0) bad("invalid lead byte");
        if (i + len > s.size()) bad("truncated sequence");
        char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
        for (int k = 1; k < len; ++k) {
            unsigned char cc = static_cast<unsigned char>(s[i + k]);
            if ((cc >> 6) != 2) bad("invalid continuation byte");
            cp = (cp << 6) | (cc & 0x3F);
        }
        static const char32_t min_for_len[5] = {0, 0, 0x80, 0x800, 0x10000};
        if (cp < min_for_len[len]) bad("overlong encoding");
        if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) bad("not a Unicode scalar value");
        out.push_back(cp);
        i += static_cast<std::size_t>(len);
    }
    return out;
}

std::vector<char32_t> parse_char_set(const std::string& spec) {
    std::vector<char32_t> cps = decode_utf8(spec);
    std::vector<char32_t> out;
    std::set<char32_t> seen;
    auto add = [&](char32_t c) {
        if (seen.insert(c).second) out.push_back(c);
    };
    for (std::size_t i = 0; i < cps.size(); ++i) {
        if (i + 2 < cps.size() && cps[i + 1] == U'-') {
            char32_t a = cps[i], b = cps[i + 2];
            if (b < a)
                throw Error(ErrorKind::InvalidArgument, "--chars: range end before its start");
            if (b - a > 0x10000)
                throw Error(ErrorKind::InvalidArgument, "--chars: range of more than 65536 chars");
            for (char32_t c = a; c <= b; ++c)
                if (c < 0xD800 || c > 0xDFFF) add(c); // a range may span the surrogates
            i += 2;
            continue;
        }
        add(cps[i]);
    }
    return out;
}

} // namespace noc

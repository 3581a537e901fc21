#include "noc/runtime/text_checks.hpp"

#include <cstdint>
#include <cstdio>

namespace noc {

namespace {

// Length of the valid UTF-8 sequence at s[i] that is not a control character, or 0.
std::size_t plain_char(const std::string& s, std::size_t i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7F) return 0;
    if (c < 0x80) return 1;
    std::size_t len = (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + len > s.size()) return 0;
    std::uint32_t cp = len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (std::size_t k = 1; k < len; ++k) {
        unsigned char cc = static_cast<unsigned char>(s[i + k]);
        if ((cc >> 6) != 2) return 0;
        cp = (cp << 6) | (cc & 0x3F);
    }
    static const std::uint32_t min_for_len[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < min_for_len[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    if (cp >= 0x80 && cp < 0xA0) return 0; // C1 controls
    return len;
}

// The code point of the valid UTF-8 sequence of `len` bytes at s[i].
std::uint32_t code_point(const std::string& s, std::size_t i, std::size_t len) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::uint32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (std::size_t k = 1; k < len; ++k)
        cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    return cp;
}

// Bidirectional formatting characters: printed as they are, they reorder what the terminal
// shows after them ("evil\u202Egnp.exe" reads as "evilexe.png").
bool is_bidi_control(std::uint32_t cp) {
    return cp == 0x061C || cp == 0x200E || cp == 0x200F || (cp >= 0x202A && cp <= 0x202E) ||
           (cp >= 0x2066 && cp <= 0x2069);
}

} // namespace

bool is_plain_text(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        std::size_t n = plain_char(s, i);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

bool is_single_path_component(const std::string& s) {
    return !s.empty() && s.size() <= 255 && s != "." && s != ".." &&
           s.find_first_of("/\\") == std::string::npos && is_plain_text(s);
}

std::string printable(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        std::size_t n = plain_char(s, i);
        if (n > 0 && is_bidi_control(code_point(s, i, n))) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(code_point(s, i, n)));
            out += buf;
            i += n;
            continue;
        }
        if (n > 0 && s[i] != '\\') {
            out.append(s, i, n);
            i += n;
            continue;
        }
        if (s[i] == '\\') {
            out += "\\\\";
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X",
                          static_cast<unsigned>(static_cast<unsigned char>(s[i])));
            out += buf;
        }
        ++i;
    }
    return out;
}

} // namespace noc

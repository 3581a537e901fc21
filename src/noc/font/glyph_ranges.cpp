#include "noc/font/glyph_ranges.hpp"

#include "noc/runtime/errors.hpp"

#include <set>

namespace noc {

namespace {

std::uint32_t parse_index(const std::string& item, const std::string& text) {
    if (text.empty() || text.size() > 5 ||
        text.find_first_not_of("0123456789") != std::string::npos)
        throw Error(ErrorKind::InvalidArgument,
                    "--glyphs: '" + item + "' is not a glyph index or a range A-B of them");
    unsigned long v = std::stoul(text);
    if (v > kMaxGlyphIndex)
        throw Error(ErrorKind::InvalidArgument,
                    "--glyphs: glyph index " + text + " exceeds " + std::to_string(kMaxGlyphIndex));
    return static_cast<std::uint32_t>(v);
}

} // namespace

std::vector<std::uint32_t> parse_glyph_ranges(const std::string& spec) {
    std::vector<std::uint32_t> out;
    std::set<std::uint32_t> seen;
    std::size_t i = 0;
    while (i <= spec.size()) {
        std::size_t j = spec.find(',', i);
        if (j == std::string::npos) j = spec.size();
        std::string item = spec.substr(i, j - i);
        while (!item.empty() && item.front() == ' ')
            item.erase(item.begin());
        while (!item.empty() && item.back() == ' ')
            item.pop_back();
        if (item.empty()) throw Error(ErrorKind::InvalidArgument, "--glyphs: empty item");
        std::size_t dash = item.find('-');
        std::uint32_t a = parse_index(item, item.substr(0, dash));
        std::uint32_t b = dash == std::string::npos ? a : parse_index(item, item.substr(dash + 1));
        if (b < a)
            throw Error(ErrorKind::InvalidArgument,
                        "--glyphs: range '" + item + "' ends before it starts");
        for (std::uint32_t g = a; g <= b; ++g)
            if (seen.insert(g).second) out.push_back(g);
        i = j + 1;
    }
    return out;
}

} // namespace noc

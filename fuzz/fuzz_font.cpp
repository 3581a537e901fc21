// libFuzzer target: any bytes given as a font either load and prepare or raise noc::Error —
// never crash, hang or allocate without bound. Each input's work is bounded by the outline
// limits of shape preprocessing (PrepareOptions), so a hostile glyph is refused, not ground on.
#include "noc/font/prepared_glyph.hpp"
#include "noc/runtime/errors.hpp"

#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > (4u << 20)) return 0;
    try {
        noc::FontFace font(std::vector<std::uint8_t>(data, data + size), "fuzz.ttf");
        // The first glyphs by index, and a few characters through the character map.
        long n = std::min<long>(font.glyph_count(), 6);
        for (long g = 0; g < n; ++g) {
            try {
                noc::prepare_glyph(font.load_glyph(static_cast<std::uint32_t>(g)));
            } catch (const noc::Error&) {
            }
        }
        for (char32_t c : {U'A', U'g', U'8', U'\u4E00'})
            if (font.has_char(c)) {
                try {
                    noc::prepare_glyph(font, c);
                } catch (const noc::Error&) {
                }
            }
    } catch (const noc::Error&) {
    }
    return 0;
}

// libFuzzer target: any bytes given as a font either load and prepare or raise noc::Error —
// never crash, hang or allocate without bound. Each input's work is bounded by the outline
// limits of shape preprocessing (PrepareOptions), here far tighter than a bake's, so one input
// takes milliseconds under the sanitizers: a hostile glyph is refused, not ground on, and the
// refusals (every limit) are exercised as often as the successes. The seeds (fuzz/corpus/font)
// are small fonts of a few glyphs, made from the test fonts with fontTools' subsetter
//   python3 -m fontTools.subset fonts/Arimo-Regular.ttf --text=AHIlo8g. --no-hinting \
//     --drop-tables+=GPOS,GSUB,GDEF,kern,DSIG --output-file=fuzz/corpus/font/arimo-AHIlo8g.ttf
// (ebgaramond-Ag8, dancingscript-Ag likewise), a CFF font (tests/support/fractional-cff.otf)
// and the crafted polygons of tests/support/make_hostile_fonts.py.
#include "noc/font/font_face.hpp"
#include "noc/geometry/glyph_fit.hpp"
#include "noc/geometry/shape_preprocess.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace {

// What prepare_glyph does, within a fuzzing budget.
void prepare(const noc::GlyphOutline& outline) {
    noc::PrepareOptions options;
    options.max_segments = 2000;
    options.max_pieces = 4000;
    options.max_crossings = 2000;
    options.max_crossing_search = 200000;
    options.max_winding_tests = 400000;
    try {
        noc::prepare_shape(noc::transform_shape(outline.shape, noc::fit_glyph(outline.bounds)),
                           options);
    } catch (const noc::Error&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > (4u << 20)) return 0;
    try {
        noc::FontFace font(std::vector<std::uint8_t>(data, data + size), "fuzz.ttf");
        // The first glyphs by index, and a few characters through the character map.
        long n = std::min<long>(font.glyph_count(), 6);
        for (long g = 0; g < n; ++g) {
            try {
                prepare(font.load_glyph(static_cast<std::uint32_t>(g)));
            } catch (const noc::Error&) {
            }
        }
        for (char32_t c : {U'A', U'g', U'8', U'\u4E00'})
            if (font.has_char(c)) {
                try {
                    prepare(font.load_glyph(font.glyph_index(c), c));
                } catch (const noc::Error&) {
                }
            }
    } catch (const noc::Error&) {
    }
    return 0;
}

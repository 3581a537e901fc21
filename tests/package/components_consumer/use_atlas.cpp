// noc::atlas: a font's line metrics through HarfBuzz.
#include "common.hpp"
#include "noc/atlas/line_metrics.hpp"
#include "noc/text/shaping_font.hpp"

int run(const std::string&, const std::string& font, const std::string&) {
    const noc::LineMetrics m = noc::line_metrics(noc::ShapingFont::from_file(font));
    std::printf("atlas: %g units an em, line height %g\n", m.units_per_em, m.line_height);
    return m.units_per_em > 0 && m.line_height > 0 ? 0 : 1;
}

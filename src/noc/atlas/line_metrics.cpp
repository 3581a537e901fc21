#include "noc/atlas/line_metrics.hpp"

#include "noc/text/shaping_font.hpp"

#include <hb-ot.h>

namespace noc {

LineMetrics line_metrics(const ShapingFont& shaping) {
    hb_font_t* font = shaping.hb();
    auto get = [&](hb_ot_metrics_tag_t tag) {
        hb_position_t v = 0;
        hb_ot_metrics_get_position_with_fallback(font, tag, &v);
        return double(v);
    };
    LineMetrics m;
    m.units_per_em = hb_face_get_upem(hb_font_get_face(font));
    m.ascender = get(HB_OT_METRICS_TAG_HORIZONTAL_ASCENDER);
    m.descender = get(HB_OT_METRICS_TAG_HORIZONTAL_DESCENDER);
    m.line_height = m.ascender - m.descender + get(HB_OT_METRICS_TAG_HORIZONTAL_LINE_GAP);
    m.underline_y = get(HB_OT_METRICS_TAG_UNDERLINE_OFFSET);
    m.underline_thickness = get(HB_OT_METRICS_TAG_UNDERLINE_SIZE);
    return m;
}

} // namespace noc

#include "noc/atlas/rect_packing.hpp"

#include "noc/runtime/errors.hpp"

// A third-party header: its own style, not ours to warn about.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#define STB_RECT_PACK_IMPLEMENTATION
#include <stb/stb_rect_pack.h>
#pragma GCC diagnostic pop

namespace noc {

bool pack_rects(std::vector<PackRect>& rects, int width, int height) {
    if (width < 1 || height < 1) throw Error(ErrorKind::InvalidArgument, "rect packing: empty bin");
    if (rects.empty()) return true;
    stbrp_context ctx;
    std::vector<stbrp_node> nodes(static_cast<std::size_t>(width));
    stbrp_init_target(&ctx, width, height, nodes.data(), width);
    std::vector<stbrp_rect> r(rects.size());
    for (std::size_t i = 0; i < rects.size(); ++i) {
        r[i].id = static_cast<int>(i);
        r[i].w = rects[i].w;
        r[i].h = rects[i].h;
    }
    int all = stbrp_pack_rects(&ctx, r.data(), static_cast<int>(r.size()));
    for (const stbrp_rect& q : r) {
        PackRect& out = rects[static_cast<std::size_t>(q.id)];
        out.packed = q.was_packed != 0;
        out.x = q.x;
        out.y = q.y;
    }
    return all != 0;
}

} // namespace noc

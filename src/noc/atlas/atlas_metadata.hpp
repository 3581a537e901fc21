#pragma once
// An atlas's metadata in the formats engines read (README.md, "noc atlas"):
//  - msdf-atlas-gen's JSON: plane bounds and advances in em, atlas bounds in pixels of the
//    page, metrics in em (emSize 1), kerning in em; yOrigin "bottom" measures y up (atlas y
//    from the page's bottom edge), "top" measures every y down (plane bounds, metrics and
//    atlas y negated / from the top edge). With several pages each glyph also names its
//    "page" and atlas.pages counts them (noc's addition).
//  - BMFont text (.fnt) and BMFont JSON (the dialect of msdf-bmfont-xml that web MSDF
//    libraries read, with distanceField): integer pixels at the atlas size, y down.
#include "noc/atlas/atlas_builder.hpp"
#include "noc/export/noc_atlas_export.h"

#include <string>
#include <vector>

namespace noc {

enum class YOrigin { Bottom, Top };

// `pages`: the file name of each page as the metadata names it (beside the metadata file).
NOC_ATLAS_EXPORT std::string msdf_atlas_json(const Atlas& atlas, YOrigin y_origin,
                                             const std::vector<std::string>& pages);
NOC_ATLAS_EXPORT std::string bmfont_text(const Atlas& atlas, const std::vector<std::string>& pages);
NOC_ATLAS_EXPORT std::string bmfont_json(const Atlas& atlas, const std::vector<std::string>& pages);

} // namespace noc

#pragma once
// The schema style files follow (docs/style-graphs.md), as JSON for programs that build editors
// from it (noc studio's controls): every node type with its role (source, band, ramp or light)
// and its parameters (key, type, whether required, and for numbers and lengths the range the
// reader accepts, a slider's range within it and the default), the blend modes, the opacity's
// range and the counts' limits. Made from the reader's own tables (style_file.cpp), so an
// editor offers what the reader takes.
#include "noc/export/noc_api_export.h"

#include <string>

namespace noc {

NOC_API_EXPORT std::string style_schema_json();

} // namespace noc

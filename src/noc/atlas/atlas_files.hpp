#pragma once
// An atlas's files as `noc atlas` writes them: its pages (page 0 the image named, page i > 0
// "<stem>-<i><ext>" beside it) as 8- or 16-bit PNG or EXR of the atlas type's channels (grey,
// RGB or RGBA), and its metadata
// (msdf-atlas-gen JSON, BMFont text, BMFont JSON) naming those pages. The outputs are reserved
// (runtime/atomic_file.hpp) when AtlasOutputs is made, before the atlas's work, and written
// together once it is done; a failure leaves every existing file as it was.
#include "noc/atlas/atlas_builder.hpp"
#include "noc/atlas/atlas_metadata.hpp"
#include "noc/export/noc_atlas_export.h"
#include "noc/runtime/atomic_file.hpp"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace noc {

enum class AtlasFormat { Png8, Png16, Exr };

// Page `page` of the atlas whose page 0 is `image`: `image` itself, else "<stem>-<page><ext>".
NOC_ATLAS_EXPORT std::string atlas_page_path(const std::string& image, std::size_t page);

struct NOC_ATLAS_EXPORT AtlasFileNames {
    std::string image;                  // page 0 (.png or .exr)
    std::string json, fnt, bmfont_json; // metadata; "" for none
    AtlasFormat format = AtlasFormat::Png8;
    YOrigin y_origin = YOrigin::Bottom; // of the JSON
};

class NOC_ATLAS_EXPORT AtlasOutputs {
  public:
    // Reserves page 0 and the metadata files (none the same file as one of `inputs`).
    AtlasOutputs(AtlasFileNames names, const std::vector<std::string>& inputs = {});
    ~AtlasOutputs();
    // Reserves the atlas's further pages, then writes every page and metadata file.
    void write(const Atlas& atlas);
    const AtlasFileNames& names() const { return names_; }

  private:
    AtlasFileNames names_;
    std::vector<std::string> inputs_;
    std::vector<std::unique_ptr<PendingOutput>> pages_, meta_;
};

} // namespace noc

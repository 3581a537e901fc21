#include "noc/cli/pack_files.hpp"

#include "noc/inference/pack_textures.hpp"
#include "noc/runtime/errors.hpp"

#include <filesystem>

namespace noc::cli {

std::vector<NocPack> read_packs(const std::vector<std::string>& paths) {
    std::vector<NocPack> packs;
    std::vector<const NocPack*> ptrs;
    for (const std::string& p : paths)
        packs.push_back(read_nocpack(p));
    for (const NocPack& p : packs)
        ptrs.push_back(&p);
    check_packs_compatible(ptrs, paths);
    return packs;
}

std::string find_font(const std::string& pack_path, const std::string& name) {
    namespace fs = std::filesystem;
    for (const fs::path& dir : {fs::path(pack_path).parent_path(), fs::path(NOC_FONT_DIR)})
        for (const char* ext : {".ttf", ".otf", ".ttc"}) {
            fs::path p = dir / (name + ext);
            std::error_code ec;
            if (fs::exists(p, ec)) return p.string();
        }
    throw Error(ErrorKind::FileNotFound, "noc render: cannot find the font file of " + name +
                                             " for shaping; pass --font FILE");
}

} // namespace noc::cli

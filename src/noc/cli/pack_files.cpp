#include "noc/cli/pack_files.hpp"

#include "noc/inference/pack_textures.hpp"
#include "noc/runtime/errors.hpp"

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

} // namespace noc::cli

// noc::pack: reads the pack (zlib checks its CRCs).
#include "common.hpp"
#include "noc/pack/nocpack.hpp"

int run(const std::string& pack, const std::string&, const std::string&) {
    const noc::NocPack p = noc::read_nocpack(pack);
    std::printf("pack: %zu glyphs\n", p.glyphs.size());
    return p.glyphs.empty() ? 1 : 0;
}

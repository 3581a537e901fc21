// pack_consumer PACK: reads a pack with noc::pack alone (no OpenCL) and prints its glyph count.
#include "noc/pack/nocpack.hpp"
#include "noc/version.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    try {
        noc::NocPack p = noc::read_nocpack(argv[1]);
        std::printf("noc %s: %zu glyphs\n", noc::kVersion, p.glyphs.size());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}

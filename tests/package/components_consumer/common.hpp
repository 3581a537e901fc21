// The components consumers' frame: each is run as `use_<component> PACK FONT OUT_DIR` (a pack
// baked from FONT, a folder to write into), prints one line and exits 0 when its check holds.
#pragma once
#include <cstdio>
#include <exception>
#include <string>

int run(const std::string& pack, const std::string& font, const std::string& out);

int main(int argc, char** argv) {
    if (argc != 4) return 2;
    try {
        return run(argv[1], argv[2], argv[3]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 1;
    }
}

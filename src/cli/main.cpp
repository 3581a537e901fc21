// noc: the Neural Outline Cache command-line tool. Turns every library error into one clear
// message on stderr and a non-zero exit.
#include "commands.hpp"
#include "noc/errors.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {

const char* kUsage =
    "usage: noc <command> [options]\n"
    "\n"
    "commands:\n"
    "  devices                       list OpenCL platforms and devices\n"
    "  sdf FONT... --chars CHARS --out DIR [--size 64] [--render 512] [--face N] [--device D]\n"
    "                                exact SDF textures (and renders) of glyphs\n"
    "\n"
    "--chars takes UTF-8 text and ranges such as A-Z; --device takes an index or a name\n"
    "substring (default: $NOC_DEVICE, else the first GPU, else the first CPU device).\n";

} // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
        !std::strcmp(argv[1], "help")) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    std::string cmd = argv[1];
    try {
        if (cmd == "devices") return noc::cli::cmd_devices(argc, argv);
        if (cmd == "sdf") return noc::cli::cmd_sdf(argc, argv);
        std::fprintf(stderr, "noc: unknown command '%s'\n\n%s", cmd.c_str(), kUsage);
        return 2;
    } catch (const noc::Error& e) {
        std::fprintf(stderr, "noc %s: error (%s): %s\n", cmd.c_str(), noc::error_kind_name(e.kind()),
                     e.what());
        return e.kind() == noc::ErrorKind::InvalidArgument ? 2 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "noc %s: error: %s\n", cmd.c_str(), e.what());
        return 1;
    }
}

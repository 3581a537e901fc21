// noc: the Neural Outline Cache command-line tool (src/noc/cli/dispatch.cpp does the work).
#include "noc/cli/commands.hpp"

int main(int argc, char** argv) {
    return noc::cli::run(argc, argv);
}

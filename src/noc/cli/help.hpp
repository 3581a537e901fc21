#pragma once
// `noc --help` and `noc <command> --help`, generated from the commands' CLI11 options so the
// usage never drifts from what parses. The synopsis (the usage lines) lists every option with
// its default, or its placeholder when it has none; the README's command reference is the
// synopses of all commands (tests/cli/cli_readme.cmake checks it).
#include "noc/cli/commands.hpp"

#include <string>

namespace noc::cli {

// "noc bake FONT -o FILE.nocpack [--chars A-Za-z0-9] ...", wrapped; continuation lines start
// with four spaces.
std::string synopsis(const CLI::App& app, const std::string& command);
// The command's usage: the synopsis, its summary, a line per option, the notes.
std::string command_help(const CLI::App& app, const Command& command);
// The list of commands.
std::string main_help(const std::vector<Command>& commands);

} // namespace noc::cli

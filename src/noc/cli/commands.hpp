#pragma once
// The `noc` subcommands. Each one's file defines its options on a CLI11 app (through
// cli/options.hpp) bound to its own state, and the work that runs once they parse: read the
// inputs, reserve the outputs, call the library, print. Errors propagate as noc::Error to run(),
// which prints one message.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace noc::cli {

struct Command {
    std::string name;
    std::string summary; // one line, for `noc --help`
    std::string notes;   // what the options cannot say, after them in `noc <command> --help`
    // Adds the command's options to `app`; returns what runs after a successful parse.
    std::function<std::function<int()>(CLI::App& app)> define;
};

Command devices_command();
Command sdf_command();
Command bake_command();
Command info_command();
Command infer_command();
Command eval_command();
Command render_command();
Command scene_command();
Command edit_command();
Command refine_command();
Command convert_command();
Command merge_command();
Command atlas_command();

// Every command, in the order `noc --help` lists them.
const std::vector<Command>& all_commands();

// Runs `noc argv[1] argv[2...]`: what main() does; returns the exit code.
int run(int argc, char** argv);

} // namespace noc::cli

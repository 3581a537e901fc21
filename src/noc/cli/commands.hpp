#pragma once
// The `noc` subcommands: each parses its arguments, calls the library and prints; errors
// propagate as noc::Error to main(), which prints one message.
namespace noc::cli {
int cmd_devices(int argc, char** argv);
int cmd_sdf(int argc, char** argv);
int cmd_bake(int argc, char** argv);
int cmd_info(int argc, char** argv);
int cmd_infer(int argc, char** argv);
int cmd_eval(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_scene(int argc, char** argv);
int cmd_edit(int argc, char** argv);
int cmd_refine(int argc, char** argv);
int cmd_atlas(int argc, char** argv);
// Dispatches argv[1]; what main() runs.
int run(int argc, char** argv);
} // namespace noc::cli

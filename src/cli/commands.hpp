#pragma once
namespace noc::cli {
int cmd_devices(int argc, char** argv);
int cmd_sdf(int argc, char** argv);
int cmd_bake(int argc, char** argv);
int cmd_info(int argc, char** argv);
int cmd_infer(int argc, char** argv);
int cmd_eval(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_scene(int argc, char** argv);
} // namespace noc::cli

#pragma once
namespace noc::cli {
int cmd_devices(int argc, char** argv);
int cmd_sdf(int argc, char** argv);
} // namespace noc::cli

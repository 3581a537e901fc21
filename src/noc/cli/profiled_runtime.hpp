#pragma once
// The device a command opens, and `--profile`: with it, the device time of every kernel name the
// command launched, printed to stderr as the command ends (not when it fails).
#include "noc/runtime/runtime.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace noc::cli {

// --profile, on every command that launches kernels (beside --device).
CLI::Option* add_profile(CLI::App& app);

class ProfiledRuntime : public Runtime {
  public:
    explicit ProfiledRuntime(const std::string& device_spec);
    ~ProfiledRuntime();
    ProfiledRuntime(const ProfiledRuntime&) = delete;
    ProfiledRuntime& operator=(const ProfiledRuntime&) = delete;
};

} // namespace noc::cli

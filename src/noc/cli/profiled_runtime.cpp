#include "noc/cli/profiled_runtime.hpp"

#include "noc/runtime/launch_report.hpp"

#include <cstdio>
#include <exception>

namespace noc::cli {

namespace {
bool g_profile = false; // one command runs per process
} // namespace

CLI::Option* add_profile(CLI::App& app) {
    return app.add_flag("--profile", g_profile,
                        "print the device time of each kernel launched, to stderr at the end");
}

ProfiledRuntime::ProfiledRuntime(const std::string& device_spec) : Runtime(device_spec) {
    if (g_profile) record_launch_times(true);
}

ProfiledRuntime::~ProfiledRuntime() {
    if (!g_profile || std::uncaught_exceptions() > 0) return;
    try {
        const std::string table = launch_time_table(launch_times());
        std::fprintf(stderr, "noc: kernel time on %s\n%s", info().name.c_str(),
                     table.empty() ? "(no kernel launched)\n" : table.c_str());
    } catch (...) {
        // A device error while reading the events: the command's own work is done.
    }
}

} // namespace noc::cli

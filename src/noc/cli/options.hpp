#pragma once
// Option definitions every command shares, on CLI11: typed numbers checked whole and within
// their range (the message names the option), -o/--out, --device, --face, --backend, and the
// "did you mean" suggestion for a mistyped name. Each command's file adds its own options
// with these, so the same option reads the same everywhere.
#include "noc/runtime/errors.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace noc::cli {

// Throws the InvalidArgument every bad command line becomes (exit 2).
[[noreturn]] void fail(const std::string& message);

// An integer option in [lo, hi]; `target` holds the default and receives the value.
CLI::Option* add_int(CLI::App& app, const std::string& name, int& target, long lo, long hi,
                     const std::string& description, const std::string& placeholder = "N");
CLI::Option* add_long(CLI::App& app, const std::string& name, long& target, long lo, long hi,
                      const std::string& description, const std::string& placeholder = "N");
// A finite number in [lo, hi], taken whole ("0.02x", "inf" and "nan" are refused).
CLI::Option* add_number(CLI::App& app, const std::string& name, double& target, double lo,
                        double hi, const std::string& description,
                        const std::string& placeholder = "X");
// A text option; a non-empty `target` is its default, shown in the usage.
CLI::Option* add_text(CLI::App& app, const std::string& name, std::string& target,
                      const std::string& description, const std::string& placeholder);
// One of `choices` (the message lists them).
CLI::Option* add_choice(CLI::App& app, const std::string& name, std::string& target,
                        const std::vector<std::string>& choices, const std::string& description);

// -o/--out: the file (or folder) a command writes; required.
CLI::Option* add_out(CLI::App& app, std::string& target, const std::string& placeholder,
                     const std::string& description);
// --device N|substring: an index or a name substring (default: $NOC_DEVICE, else the first GPU,
// else the first CPU device).
CLI::Option* add_device(CLI::App& app, std::string& target);
// --face N: the face of a font collection.
CLI::Option* add_face(CLI::App& app, int& target);
// --backend auto|image|buffer: the texture pool's storage (default: the device's).
CLI::Option* add_backend(CLI::App& app, std::string& target);

// Whether the option was on the command line.
inline bool given(const CLI::Option* o) {
    return o && o->count() > 0;
}

// The closest of `names` to `typed` when it is close enough to be a typo, else "".
std::string closest_name(const std::string& typed, const std::vector<std::string>& names);

} // namespace noc::cli

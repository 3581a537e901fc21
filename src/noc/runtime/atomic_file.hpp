#pragma once
// Output that never leaves a half-written file: write a temporary beside the target, then
// rename it into place. A failure at any point leaves an existing target as it was.
#include "noc/runtime/errors.hpp"

#include <cstddef>
#include <string>

namespace noc {

// A hidden temporary name in the target's directory that keeps its extension (image writers
// pick the format by it): "dir/.stem.tmp<pid>-<n>.ext".
std::string temporary_path_beside(const std::string& path);

// Renames tmp onto path; on failure removes tmp and throws `kind` naming path.
void move_into_place(const std::string& tmp, const std::string& path, ErrorKind kind);

// Writes bytes to path atomically; throws ErrorKind::Io.
void write_file_atomically(const std::string& path, const void* data, std::size_t size);

} // namespace noc

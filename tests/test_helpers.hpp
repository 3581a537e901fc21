#pragma once
// Shared fixtures. The OpenCL runtime is created on first use, never during static
// initialisation (Catch2 lists tests before any of them run).
#include "noc/cl_runtime.hpp"
#include "noc/font_loader.hpp"

#include <string>
#include <vector>

namespace noc::test {

Runtime& runtime();
std::string font_path(const std::string& file);
// The five fonts of the data set (SPEC §6).
const std::vector<std::string>& dataset_fonts();
// A-Z a-z 0-9
std::vector<char32_t> dataset_chars();

} // namespace noc::test

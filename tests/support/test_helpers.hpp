#pragma once
// Shared fixtures. The OpenCL runtime is created on first use, never during static
// initialisation (Catch2 lists tests before any of them run).
#include "noc/font/prepared_glyph.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <string>
#include <vector>

namespace noc::test {

Runtime& runtime();
std::string font_path(const std::string& file);
// A file of tests/support (test data made by the scripts there, e.g. fractional-cff.otf).
std::string support_path(const std::string& file);
// The five fonts of the data set.
const std::vector<std::string>& dataset_fonts();
// A-Z a-z 0-9
std::vector<char32_t> dataset_chars();

// Glyphs of a font in fonts/ (a file name there), prepared for the SDF kernels.
std::vector<PreparedGlyph> prepared_glyphs(const std::string& font_file,
                                           const std::vector<char32_t>& chars);
// A-Z a-z 0-9 of one data-set font.
std::vector<PreparedGlyph> dataset_glyphs(const std::string& font_file);
std::vector<const PreparedShape*> shapes_of(const std::vector<PreparedGlyph>& glyphs);
// Their exact size×size grids from the SDF kernel (one launch).
std::vector<SdfGrid> exact_grids(Runtime& rt, const std::vector<PreparedGlyph>& glyphs, int size);

// The kernels of tests/ (tests/**/*.cl), embedded at build time, never in the library.
KernelSourceSet test_kernel_sources();
// A program of library kernel files followed by test kernel files, with `options`.
cl::Program test_program(const std::vector<std::string>& library_sources,
                         const std::vector<std::string>& test_sources,
                         const std::string& options = {});

} // namespace noc::test

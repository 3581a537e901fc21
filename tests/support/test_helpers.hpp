#pragma once
// Shared fixtures. The OpenCL runtime is created on first use, never during static
// initialisation (Catch2 lists tests before any of them run).
#include "noc/font/prepared_glyph.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace noc::test {

// The tests' one device: chosen once, as users get it ($NOC_DEVICE, else the first GPU, else the
// first CPU device; src/noc/runtime/device.cpp). Every test that launches kernels uses it.
Runtime& runtime();

// What some tests need of that device. A test that needs what the device lacks says so and
// returns early (Catch2 2.13 has no SKIP): NOC_TEST_NEEDS(need) at its top, or
// `if (test::lacks(need, what)) continue;` around one variant (an image backend in a loop
// over backends). The warning reads "skipped on <device>: <reason>". Tests that need a
// capability as a whole carry a tag so device runs can leave them out: [needs-loops].
enum class Need {
    Images,         // CL_DEVICE_IMAGE_SUPPORT with image arrays (the image pool and frame)
    UnlimitedLoops, // no loop-iteration limit (runtime/loop_limit.hpp): training kernels
};
// Why the device cannot run what needs `need`, or "" when it can.
std::string missing(Need need);
// True (after the warning, naming `what`) when the device lacks `need`.
bool lacks(Need need, const std::string& what);
#define NOC_TEST_NEEDS(need)                                                                       \
    do {                                                                                           \
        if (::noc::test::lacks(need, "this test")) return;                                         \
    } while (false)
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

// Packs for the tests of what comes after training. random_glyph_pack: `glyphs` (of the font
// `font_file` in fonts/) with their glyph table, fits, exact masks at 64 and seeded random models
// (seed + glyph). quick_bake: `chars` baked for real with few iterations (400, batch 4096).
NocPack random_glyph_pack(const std::string& font_file, const std::vector<PreparedGlyph>& glyphs,
                          std::uint64_t seed);
NocPack quick_bake(const std::string& font_file, const std::vector<char32_t>& chars,
                   std::uint64_t seed);

// A fresh, empty folder for a test's files: <temp>/noc-tests-<pid>/<name>, emptied if there.
std::filesystem::path scratch_dir(const std::string& name);
// A file's bytes ("" when it cannot be read).
std::string file_contents(const std::filesystem::path& file);

// The kernels of tests/ (tests/**/*.cl), embedded at build time, never in the library.
KernelSourceSet test_kernel_sources();
// A program of library kernel files followed by test kernel files, with `options`.
cl::Program test_program(const std::vector<std::string>& library_sources,
                         const std::vector<std::string>& test_sources,
                         const std::string& options = {});

} // namespace noc::test

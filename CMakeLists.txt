cmake_minimum_required(VERSION 3.20)
project(noc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NOC_BUILD_TESTS "Build the Catch2 test suite" ON)
option(NOC_BUILD_BENCHES "Build the benchmarks" ON)
option(NOC_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)

find_package(OpenCL REQUIRED)
find_package(Freetype REQUIRED)
find_package(ZLIB REQUIRED)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 (absent without OpenCV's -dev
# package), so OIIO is found through pkg-config instead.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

if(NOC_BUILD_FUZZERS)
  # Instrument the libraries too, so libFuzzer sees coverage inside the parsers.
  add_compile_options(-fsanitize=fuzzer-no-link,address)
  add_link_options(-fsanitize=address)
endif()

set(NOC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# --- kernels/*.cl embedded into the binary -------------------------------------------------
file(GLOB NOC_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cl)
list(SORT NOC_KERNEL_SOURCES)
set(NOC_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/generated/kernel_sources.cpp)
string(REPLACE ";" "|" NOC_KERNEL_LIST "${NOC_KERNEL_SOURCES}")
add_custom_command(
  OUTPUT ${NOC_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${NOC_EMBEDDED} "-DSOURCES=${NOC_KERNEL_LIST}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_kernels.cmake
  DEPENDS ${NOC_KERNEL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_kernels.cmake
  COMMENT "Embedding OpenCL kernels" VERBATIM)

# One library per dependency: noc::<name> from src/<name>/ with its headers in include/.
function(noc_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(noc_${name} ${ARG_SOURCES})
  add_library(noc::${name} ALIAS noc_${name})
  set_target_properties(noc_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME noc_${name})
  target_include_directories(noc_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(noc_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(noc_${name} PRIVATE ${NOC_WARNINGS})
endfunction()

# noc::core: OpenCL runtime, geometry, exact SDF, model, inference, rendering (needs only OpenCL)
noc_add_library(core PUBLIC OpenCL::OpenCL SOURCES
  src/core/errors.cpp
  src/core/atomic_file.cpp
  src/core/cl_runtime.cpp
  src/core/kernel_sources.cpp
  src/core/segment_math.cpp
  src/core/shape.cpp
  src/core/shape_preprocess.cpp
  src/core/glyph_fit.cpp
  src/core/sdf_reference.cpp
  src/core/sdf_sampler.cpp
  src/core/render_path.cpp
  src/core/coverage_reference.cpp
  src/core/model_config.cpp
  src/core/cache_buffer_layout.cpp
  src/core/model_reference.cpp
  src/core/model_init.cpp
  src/core/sample_pool.cpp
  src/core/trainer.cpp
  src/core/model_kernels.cpp
  src/core/model_error.cpp
  src/core/metrics.cpp
  src/core/texture_pool.cpp
  src/core/cache_buffer.cpp
  src/core/batch_fused_inference.cpp
  src/core/scene.cpp
  src/core/rasterizer.cpp
  ${NOC_EMBEDDED})
target_compile_definitions(noc_core PUBLIC
  CL_TARGET_OPENCL_VERSION=300 CL_HPP_TARGET_OPENCL_VERSION=300 CL_HPP_MINIMUM_OPENCL_VERSION=110
  CL_HPP_ENABLE_EXCEPTIONS)
# noc::font: FreeType outlines
noc_add_library(font SOURCES src/font/font_loader.cpp src/font/prepared_glyph.cpp
  PUBLIC noc_core PRIVATE Freetype::Freetype)
# noc::pack: the .nocpack file (zlib for CRC-32)
noc_add_library(pack SOURCES src/pack/nocpack.cpp PUBLIC noc_core PRIVATE ZLIB::ZLIB)
# noc::text: HarfBuzz shaping into glyph instances
pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)
noc_add_library(text SOURCES src/text/text_layout.cpp PUBLIC noc_core noc_pack
  PRIVATE PkgConfig::HARFBUZZ)
# noc::image: OpenImageIO output
noc_add_library(image SOURCES src/image/image_io.cpp PUBLIC noc_core PRIVATE PkgConfig::OIIO)

# --- the noc command-line tool -------------------------------------------------------------
add_executable(noc
  src/cli/main.cpp
  src/cli/char_set.cpp
  src/cli/cmd_devices.cpp
  src/cli/cmd_sdf.cpp
  src/cli/cmd_bake.cpp
  src/cli/bake_job.cpp
  src/cli/cmd_eval.cpp
  src/cli/cmd_render.cpp
  src/cli/progress.cpp)
target_include_directories(noc PRIVATE src/cli)
target_link_libraries(noc PRIVATE noc_core noc_font noc_pack noc_text noc_image)
target_compile_definitions(noc PRIVATE NOC_FONT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fonts")
target_compile_options(noc PRIVATE ${NOC_WARNINGS})

# Where tests and benchmarks find data, and where PoCL keeps its kernel cache during tests.
set(NOC_FONT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fonts)
set(NOC_CFF_TEST_FONT /usr/share/fonts/opentype/freefont/FreeSans.otf CACHE FILEPATH
    "A CFF-flavoured OpenType font for the cubic-outline tests (Debian: fonts-freefont-otf)")
set(NOC_POCL_CACHE ${CMAKE_CURRENT_BINARY_DIR}/pocl-cache)

if(NOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NOC_BUILD_BENCHES)
  add_subdirectory(benches)
endif()
if(NOC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# --- install and find_package(noc) ---------------------------------------------------------
install(TARGETS noc_core noc_font noc_pack noc_text noc_image EXPORT nocTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS noc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/core/include/ src/font/include/ src/pack/include/ src/text/include/ src/image/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT nocTargets NAMESPACE noc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/noc)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/nocConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/nocConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/noc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nocConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nocConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/nocConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/noc)

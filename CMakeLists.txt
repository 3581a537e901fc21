cmake_minimum_required(VERSION 3.20)
# A build of its own folder (tools/setup.sh: build/): one configured in the source tree would
# scatter its files among the sources.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "noc: configure into a build folder (cmake -S . -B build), not the source "
                      "tree; remove the CMakeCache.txt and CMakeFiles/ this run left there")
endif()
project(noc VERSION 0.1.0 LANGUAGES C CXX) # C: the C API's tests and consumers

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
option(NOC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Python module: on when pybind11 is found, off in instrumented builds (an ASan runtime
# cannot be loaded into an uninstrumented interpreter). Debian's python3 by default: the one
# python3-dev and python3-numpy belong to (-DPYTHON_EXECUTABLE=... for another).
if(NOT NOC_SANITIZE AND NOT NOC_BUILD_FUZZERS)
  if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(pybind11 CONFIG QUIET)
endif()
set(NOC_PYTHON_DEFAULT OFF)
if(pybind11_FOUND)
  set(NOC_PYTHON_DEFAULT ON)
endif()
option(NOC_BUILD_PYTHON "Build the Python module (pybind11)" ${NOC_PYTHON_DEFAULT})
if(NOC_BUILD_PYTHON AND (NOC_SANITIZE OR NOC_BUILD_FUZZERS))
  message(FATAL_ERROR "NOC_BUILD_PYTHON needs a build without NOC_SANITIZE and NOC_BUILD_FUZZERS")
endif()
if(NOC_BUILD_PYTHON AND NOT pybind11_FOUND)
  find_package(pybind11 CONFIG REQUIRED) # says what is missing (Debian: pybind11-dev)
endif()

include(GNUInstallDirs)
include(cmake/NocKernels.cmake)

find_package(OpenCL REQUIRED)
find_package(Freetype REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto) # SHA-256 of font files
find_package(PkgConfig REQUIRED)
# NOC_HARFBUZZ: the prefix the installed config uses too, so a consumer's HARFBUZZ_* stay theirs.
pkg_check_modules(NOC_HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)

if(NOC_SANITIZE)
  # Any undefined behaviour, float-to-int overflow included (GCC's `undefined` lacks it), stops
  # the program with a report, so a test run fails on it.
  set(NOC_SANITIZERS address,undefined,float-cast-overflow)
  add_compile_options(-fsanitize=${NOC_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${NOC_SANITIZERS})
endif()
if(NOC_BUILD_FUZZERS)
  # Instrument the libraries too, so libFuzzer sees coverage inside the parsers.
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT NOC_SANITIZE)
    add_compile_options(-fsanitize=address)
    add_link_options(-fsanitize=address)
  endif()
endif()

set(NOC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
set(NOC_SRC ${PROJECT_SOURCE_DIR}/src/noc)

# --- kernels/**/*.cl and the host/kernel contract, embedded into the library ---------------
file(GLOB_RECURSE NOC_KERNEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/kernels/*.cl)
list(SORT NOC_KERNEL_SOURCES)
noc_embed_kernels(NOC_EMBEDDED FUNCTION noc::library_kernel_sources
  ROOT ${PROJECT_SOURCE_DIR}/kernels SOURCES ${NOC_KERNEL_SOURCES}
  EXTRA "kernel_contract.h=${NOC_SRC}/runtime/kernel_contract.h")

# The version, for programs (noc/version.h for C, noc/version.hpp; generated and installed).
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/noc/version.h @ONLY)
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/noc/version.hpp @ONLY)

# One library per set of dependencies: noc::<name>, headers rooted at src/ ("noc/<stage>/x.hpp").
# Shared builds are versioned (SONAME libnoc_<name>.so.<major>.<minor>: the ABI may change with
# every minor version before 1.0) and find their siblings beside them. Symbols are hidden unless
# a header marks them NOC_<NAME>_EXPORT (the generated noc/export/noc_<name>_export.h).
include(GenerateExportHeader)
function(noc_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(noc_${name} ${ARG_SOURCES})
  add_library(noc::${name} ALIAS noc_${name})
  set_target_properties(noc_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME noc_${name}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "$ORIGIN" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  generate_export_header(noc_${name} BASE_NAME noc_${name}
    EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/generated/noc/export/noc_${name}_export.h)
  target_include_directories(noc_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(noc_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(noc_${name} PRIVATE ${NOC_WARNINGS})
endfunction()

# noc::base: everything that needs no device — errors and files, geometry, the texel grid and
# the C++ twins of every kernel, the model's layout, scenes and metrics.
noc_add_library(base SOURCES
  ${NOC_SRC}/runtime/errors.cpp
  ${NOC_SRC}/runtime/atomic_file.cpp
  ${NOC_SRC}/runtime/output_lock.cpp
  ${NOC_SRC}/runtime/temporary_file.cpp
  ${NOC_SRC}/runtime/bounded_file.cpp
  ${NOC_SRC}/runtime/host_memory.cpp
  ${NOC_SRC}/runtime/random.cpp
  ${NOC_SRC}/runtime/text_checks.cpp
  ${NOC_SRC}/runtime/pocl_cache.cpp
  ${NOC_SRC}/geometry/shape.cpp
  ${NOC_SRC}/geometry/segment_math.cpp
  ${NOC_SRC}/geometry/prepared_shape.cpp
  ${NOC_SRC}/geometry/winding.cpp
  ${NOC_SRC}/geometry/shape_preprocess.cpp
  ${NOC_SRC}/geometry/edge_colouring.cpp
  ${NOC_SRC}/geometry/visible_outline.cpp
  ${NOC_SRC}/geometry/glyph_fit.cpp
  ${NOC_SRC}/font/char_set.cpp
  ${NOC_SRC}/font/charset_file.cpp
  ${NOC_SRC}/font/glyph_ranges.cpp
  ${NOC_SRC}/font/font_file.cpp
  ${NOC_SRC}/sdf/texel_grid.cpp
  ${NOC_SRC}/sdf/sdf_reference.cpp
  ${NOC_SRC}/sdf/msdf_reference.cpp
  ${NOC_SRC}/sdf/coverage_distance.cpp
  ${NOC_SRC}/model/model_config.cpp
  ${NOC_SRC}/model/cache_buffer_layout.cpp
  ${NOC_SRC}/model/model_init.cpp
  ${NOC_SRC}/model/model_reference.cpp
  ${NOC_SRC}/model/training_settings.cpp
  ${NOC_SRC}/model/lr_schedule.cpp
  ${NOC_SRC}/model/train_reference.cpp
  ${NOC_SRC}/model/pixel_samples.cpp
  ${NOC_SRC}/inference/mask_refinement.cpp
  ${NOC_SRC}/inference/reference_texture.cpp
  ${NOC_SRC}/style/style_graph.cpp
  ${NOC_SRC}/style/style_math.cpp
  ${NOC_SRC}/style/style_reference.cpp
  ${NOC_SRC}/style/style_codegen.cpp
  ${NOC_SRC}/render/render_reference.cpp
  ${NOC_SRC}/render/effect_style.cpp
  ${NOC_SRC}/render/scene.cpp
  ${NOC_SRC}/render/scene_reference.cpp
  ${NOC_SRC}/render/scene_backward_reference.cpp
  ${NOC_SRC}/eval/metrics.cpp
  ${NOC_SRC}/geometry/coverage_reference.cpp
  ${NOC_SRC}/baseline/nerf_config.cpp
  ${NOC_SRC}/baseline/nerf_reference.cpp
  ${NOC_SRC}/baseline/gaussian_config.cpp
  ${NOC_SRC}/baseline/gaussian_reference.cpp
  ${NOC_SRC}/baseline/scene_opacity_reference.cpp)
# noc::pack: the .nocpack file (zlib for CRC-32); no OpenCL.
noc_add_library(pack SOURCES ${NOC_SRC}/pack/nocpack.cpp ${NOC_SRC}/pack/half_float.cpp
  ${NOC_SRC}/pack/pack_shards.cpp ${NOC_SRC}/pack/section_sink.cpp ${NOC_SRC}/pack/model_spill.cpp
  PUBLIC noc_base PRIVATE ZLIB::ZLIB)
# noc::core: the OpenCL runtime and the device side of every stage.
noc_add_library(core PUBLIC noc_base noc_pack OpenCL::OpenCL SOURCES
  ${NOC_SRC}/runtime/cl_error.cpp
  ${NOC_SRC}/runtime/device.cpp
  ${NOC_SRC}/runtime/runtime.cpp
  ${NOC_SRC}/runtime/loop_limit.cpp
  ${NOC_SRC}/runtime/launch.cpp
  ${NOC_SRC}/runtime/launch_report.cpp
  ${NOC_SRC}/runtime/launch_params.cpp
  ${NOC_SRC}/runtime/device_memory.cpp
  ${NOC_SRC}/runtime/kernel_sources.cpp
  ${NOC_SRC}/sdf/sdf_sampler.cpp
  ${NOC_SRC}/sdf/msdf_sampler.cpp
  ${NOC_SRC}/model/model_program.cpp
  ${NOC_SRC}/model/training_samples.cpp
  ${NOC_SRC}/model/adam_state.cpp
  ${NOC_SRC}/model/model_optimizer.cpp
  ${NOC_SRC}/model/training_loop.cpp
  ${NOC_SRC}/model/train_launch.cpp
  ${NOC_SRC}/model/trainer.cpp
  ${NOC_SRC}/model/training_memory.cpp
  ${NOC_SRC}/model/train_report.cpp
  ${NOC_SRC}/model/fine_tuner.cpp
  ${NOC_SRC}/inference/cache_buffer.cpp
  ${NOC_SRC}/inference/texture_pool.cpp
  ${NOC_SRC}/inference/batch_fused_inference.cpp
  ${NOC_SRC}/inference/pack_textures.cpp
  ${NOC_SRC}/render/render_path.cpp
  ${NOC_SRC}/render/render_backward.cpp
  ${NOC_SRC}/render/rasterizer.cpp
  ${NOC_SRC}/render/rasterizer_backward.cpp
  ${NOC_SRC}/feedback/feedback_losses.cpp
  ${NOC_SRC}/feedback/edit_settings.cpp
  ${NOC_SRC}/feedback/edit_frame.cpp
  ${NOC_SRC}/feedback/glyph_edit.cpp
  ${NOC_SRC}/feedback/scene_edit.cpp
  ${NOC_SRC}/eval/model_accuracy.cpp
  ${NOC_SRC}/baseline/nerf_trainer.cpp
  ${NOC_SRC}/baseline/nerf_train_launch.cpp
  ${NOC_SRC}/baseline/nerf_render.cpp
  ${NOC_SRC}/baseline/gaussian_trainer.cpp
  ${NOC_SRC}/baseline/gaussian_render.cpp
  ${NOC_SRC}/baseline/nerf_scene.cpp
  ${NOC_SRC}/baseline/gaussian_scene.cpp
  ${NOC_EMBEDDED})
# Most of the core's files include the OpenCL C++ bindings, about 1.5 s of parsing each: parse
# them once for the target (the one header that configures them, runtime/opencl.hpp).
target_precompile_headers(noc_core PRIVATE ${NOC_SRC}/runtime/opencl.hpp)
# No compile definitions reach consumers: noc/runtime/opencl.hpp configures the OpenCL C++
# bindings for the library's own sources, and no installed header includes it.
# noc::font: FreeType outlines and metrics (HarfBuzz draws CFF outlines, keeping their fractions).
noc_add_library(font SOURCES ${NOC_SRC}/font/font_face.cpp ${NOC_SRC}/font/prepared_glyph.cpp
  ${NOC_SRC}/font/sha256.cpp ${NOC_SRC}/font/glyph_set.cpp ${NOC_SRC}/font/harfbuzz_font.cpp
  ${NOC_SRC}/font/freetype_face.cpp
  PUBLIC noc_base PRIVATE Freetype::Freetype PkgConfig::NOC_HARFBUZZ OpenSSL::Crypto)
# noc::text: HarfBuzz shaping into glyph instances.
noc_add_library(text SOURCES ${NOC_SRC}/text/shaping_font.cpp ${NOC_SRC}/text/text_layout.cpp
  PUBLIC noc_base noc_pack PRIVATE noc_font PkgConfig::NOC_HARFBUZZ)
# noc::image: PNG through libpng, EXR through OpenEXR (what noc reads and writes, and no more).
noc_add_library(image SOURCES ${NOC_SRC}/image/image_io.cpp PUBLIC noc_base
  PRIVATE PNG::PNG OpenEXR::OpenEXR)
# Optionally every other format through OpenImageIO (Debian: libopenimageio-dev): off by default,
# since it loads some 240 more shared libraries (README, "Library").
option(NOC_WITH_OPENIMAGEIO "Read and write image formats beyond PNG and EXR with OpenImageIO" OFF)
if(NOC_WITH_OPENIMAGEIO)
  # Through pkg-config: Debian 12's OpenImageIOConfig.cmake names tools and OpenCV headers that
  # other packages install.
  pkg_check_modules(NOC_OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)
  target_link_libraries(noc_image PRIVATE PkgConfig::NOC_OIIO)
  target_compile_definitions(noc_image PRIVATE NOC_HAVE_OPENIMAGEIO=1)
endif()
# noc::noc: the library API (bake a font, infer a pack, render text, evaluate) over all of them.
noc_add_library(api PUBLIC noc_core noc_font noc_pack noc_text noc_image SOURCES
  ${NOC_SRC}/pipeline/bake.cpp
  ${NOC_SRC}/pipeline/bake_job.cpp
  ${NOC_SRC}/pipeline/evaluate_fonts.cpp
  ${NOC_SRC}/pipeline/pack_font.cpp
  ${NOC_SRC}/pipeline/infer.cpp
  ${NOC_SRC}/pipeline/refine.cpp
  ${NOC_SRC}/pipeline/text_renderer.cpp
  ${NOC_SRC}/style/style_file.cpp
  ${NOC_SRC}/style/style_json.cpp
  ${NOC_SRC}/pipeline/exact_sdf.cpp
  ${NOC_SRC}/eval/evaluation.cpp
  ${NOC_SRC}/eval/baseline_eval.cpp)
set_target_properties(noc_api PROPERTIES EXPORT_NAME noc OUTPUT_NAME noc)
# Style files are JSON, read with nlohmann/json (Debian: nlohmann-json3-dev; header-only and
# private, so nothing of it reaches noc's installed headers or its consumers).
find_path(NOC_JSON_INCLUDE nlohmann/json.hpp REQUIRED DOC "Debian: nlohmann-json3-dev")
target_include_directories(noc_api SYSTEM PRIVATE ${NOC_JSON_INCLUDE})
# The installed `noc` finds its libraries relative to itself (a prefix can move).
file(RELATIVE_PATH NOC_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
add_library(noc::noc ALIAS noc_api)
# noc::atlas: glyph atlases for engines (layout, stb_rect_pack packing, fields from fonts and
# packs, HarfBuzz kerning and metrics, msdf-atlas-gen / BMFont metadata), above noc::noc.
find_path(NOC_STB_INCLUDE stb/stb_rect_pack.h REQUIRED DOC "Debian: libstb-dev")
noc_add_library(atlas PUBLIC noc_api PRIVATE PkgConfig::NOC_HARFBUZZ SOURCES
  ${NOC_SRC}/atlas/atlas_layout.cpp
  ${NOC_SRC}/atlas/rect_packing.cpp
  ${NOC_SRC}/atlas/atlas_fields.cpp
  ${NOC_SRC}/atlas/msdf_fields.cpp
  ${NOC_SRC}/atlas/line_metrics.cpp
  ${NOC_SRC}/atlas/kerning_pairs.cpp
  ${NOC_SRC}/atlas/atlas_builder.cpp
  ${NOC_SRC}/atlas/atlas_metadata.cpp
  ${NOC_SRC}/atlas/atlas_files.cpp)
target_include_directories(noc_atlas SYSTEM PRIVATE ${NOC_STB_INCLUDE})
# noc::capi: the C API (noc/capi/noc_c.h) over noc::noc. Only its entry points are exported
# from a shared build; noc::noc stays a private dependency (linked, never included).
noc_add_library(capi PRIVATE noc_api SOURCES
  ${NOC_SRC}/capi/capi_call.cpp
  ${NOC_SRC}/capi/capi_context.cpp
  ${NOC_SRC}/capi/capi_pack.cpp
  ${NOC_SRC}/capi/capi_bake.cpp
  ${NOC_SRC}/capi/capi_textures.cpp
  ${NOC_SRC}/capi/capi_render.cpp)
target_compile_definitions(noc_capi PRIVATE NOC_CAPI_BUILDING)
# A C program links the C++ runtime through noc::capi (static builds; shared ones need nothing).
if(NOT BUILD_SHARED_LIBS)
  set_property(TARGET noc_capi APPEND PROPERTY INTERFACE_LINK_LIBRARIES stdc++ m)
endif()

# --- noc studio: the procedural editor, a local web page over noc::noc (docs/studio.md) -------
# cpp-httplib (Debian: libcpp-httplib-dev) serves it; without it noc builds without `noc studio`.
pkg_check_modules(NOC_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
if(NOC_HTTPLIB_FOUND)
  set(NOC_WITH_STUDIO ON)
  # The page (web/studio/), embedded at build time by the kernels' embedder.
  file(GLOB NOC_STUDIO_WEB CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/studio/*)
  list(SORT NOC_STUDIO_WEB)
  noc_embed_kernels(NOC_STUDIO_WEB_CPP FUNCTION noc::studio::web_files
    ROOT ${PROJECT_SOURCE_DIR}/web/studio SOURCES ${NOC_STUDIO_WEB})
  add_library(noc_studio STATIC
    ${NOC_SRC}/studio/studio_guard.cpp
    ${NOC_SRC}/studio/job_worker.cpp
    ${NOC_SRC}/studio/studio_session.cpp
    ${NOC_SRC}/studio/studio_api.cpp
    ${NOC_SRC}/studio/studio_server.cpp
    ${NOC_STUDIO_WEB_CPP})
  target_link_libraries(noc_studio PUBLIC noc_api PRIVATE PkgConfig::NOC_HTTPLIB)
  target_include_directories(noc_studio SYSTEM PRIVATE ${NOC_JSON_INCLUDE})
  target_compile_options(noc_studio PRIVATE ${NOC_WARNINGS})
else()
  set(NOC_WITH_STUDIO OFF)
  message(STATUS "noc: building without `noc studio` (cpp-httplib not found; Debian: "
                 "libcpp-httplib-dev)")
endif()

# --- the noc command-line tool: a thin layer over noc::noc ---------------------------------
find_package(CLI11 2.1 REQUIRED CONFIG) # Debian's libcli11-dev (header-only)
add_library(noc_cli STATIC
  ${NOC_SRC}/cli/dispatch.cpp
  ${NOC_SRC}/cli/options.cpp
  ${NOC_SRC}/cli/profiled_runtime.cpp
  ${NOC_SRC}/cli/help.cpp
  ${NOC_SRC}/cli/info_json.cpp
  ${NOC_SRC}/cli/progress.cpp
  ${NOC_SRC}/cli/style_options.cpp
  ${NOC_SRC}/cli/scene_options.cpp
  ${NOC_SRC}/cli/pack_files.cpp
  ${NOC_SRC}/cli/output_set.cpp
  ${NOC_SRC}/cli/cmd_devices.cpp
  ${NOC_SRC}/cli/cmd_sdf.cpp
  ${NOC_SRC}/cli/cmd_bake.cpp
  ${NOC_SRC}/cli/cmd_info.cpp
  ${NOC_SRC}/cli/cmd_infer.cpp
  ${NOC_SRC}/cli/cmd_eval.cpp
  ${NOC_SRC}/cli/cmd_render.cpp
  ${NOC_SRC}/cli/cmd_scene.cpp
  ${NOC_SRC}/cli/cmd_edit.cpp
  ${NOC_SRC}/cli/cmd_refine.cpp
  ${NOC_SRC}/cli/cmd_convert.cpp
  ${NOC_SRC}/cli/cmd_merge.cpp
  ${NOC_SRC}/cli/cmd_atlas.cpp)
target_link_libraries(noc_cli PUBLIC noc_api noc_atlas CLI11::CLI11)
if(NOC_WITH_STUDIO)
  target_sources(noc_cli PRIVATE ${NOC_SRC}/cli/cmd_studio.cpp)
  target_link_libraries(noc_cli PUBLIC noc_studio)
  # dispatch.cpp lists the command (only its flags change: the other files keep their cache).
  set_property(SOURCE ${NOC_SRC}/cli/dispatch.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    NOC_WITH_STUDIO=1)
endif()
target_compile_options(noc_cli PRIVATE ${NOC_WARNINGS})
# CLI11 is header-only and costs ~5 s a file to parse: parse it once for the command files.
target_precompile_headers(noc_cli PRIVATE <CLI/CLI.hpp>)
# The command line parses arguments and calls the library (which keeps -O3): -O1 compiles its
# inline CLI11 templates in about 60% of the time.
target_compile_options(noc_cli PRIVATE $<$<CONFIG:Release>:-O1>)
add_executable(noc ${NOC_SRC}/cli/main.cpp)
target_link_libraries(noc PRIVATE noc_cli)
set_target_properties(noc PROPERTIES INSTALL_RPATH "$ORIGIN/${NOC_BIN_TO_LIB}")
target_compile_options(noc PRIVATE ${NOC_WARNINGS})

# Where tests and benchmarks find data, and where PoCL keeps its kernel cache during tests.
set(NOC_FONT_DIR ${PROJECT_SOURCE_DIR}/fonts)
set(NOC_CFF_TEST_FONT /usr/share/fonts/opentype/freefont/FreeSans.otf CACHE FILEPATH
    "A CFF-flavoured OpenType font for the cubic-outline tests (Debian: fonts-freefont-otf)")
set(NOC_TYPE1_TEST_FONT /usr/share/fonts/type1/urw-base35/C059-Roman.t1 CACHE FILEPATH
    "A PostScript Type 1 font, which HarfBuzz reads through FreeType (Debian: fonts-urw-base35)")
# A cache variable so that tools/noc-test's sanitizer build reuses the Release build's kernels:
# the kernels and their build options are the same, and PoCL compiling them again took a share
# of that stage.
set(NOC_POCL_CACHE ${CMAKE_CURRENT_BINARY_DIR}/pocl-cache CACHE PATH
    "PoCL's kernel cache for the tests and benchmarks")

# The module before the tests: they read the Python and the install folder it sets (on a first
# configure too).
if(NOC_BUILD_PYTHON)
  add_subdirectory(src/noc/python)
endif()
if(NOC_BUILD_TESTS OR NOC_BUILD_BENCHES)
  add_subdirectory(tests/support)
endif()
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

# --- install, find_package(noc) and pkg-config ------------------------------------------------
# Each library is a component with its own exported targets file, and the config finds only the
# dependencies of the components asked for (cmake/nocConfig.cmake.in).
set(NOC_COMPONENTS base pack core font text image noc atlas capi)
set(NOC_TARGET_base noc_base)
set(NOC_TARGET_pack noc_pack)
set(NOC_TARGET_core noc_core)
set(NOC_TARGET_font noc_font)
set(NOC_TARGET_text noc_text)
set(NOC_TARGET_image noc_image)
set(NOC_TARGET_noc noc_api)
set(NOC_TARGET_atlas noc_atlas)
set(NOC_TARGET_capi noc_capi)
foreach(c IN LISTS NOC_COMPONENTS)
  install(TARGETS ${NOC_TARGET_${c}} EXPORT noc-${c}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT noc-${c} NAMESPACE noc:: FILE noc-${c}-targets.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/noc)
endforeach()
install(TARGETS noc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The headers of the device side (those that name OpenCL types; docs/architecture.md, "The
# library boundary") and the C API's internals stay in the source tree: programs see OpenCL only
# through their own headers. tests/package checks that the installed ones compile together with
# a consumer's own CL_HPP_* settings.
set(NOC_INTERNAL_HEADERS
  baseline/gaussian_device.hpp baseline/nerf_train_launch.hpp
  runtime/opencl.hpp runtime/runtime_cl.hpp runtime/device_memory.hpp runtime/launch.hpp
  runtime/loop_limit.hpp
  runtime/kernel_sources.hpp runtime/cl_error.hpp sdf/sdf_sampler.hpp sdf/msdf_sampler.hpp
  model/model_program.hpp
  model/training_samples.hpp model/fine_tuner.hpp model/adam_state.hpp model/model_optimizer.hpp
  model/train_launch.hpp
  inference/cache_buffer.hpp
  inference/texture_pool.hpp inference/batch_fused_inference.hpp inference/pack_textures.hpp
  render/render_path.hpp render/render_backward.hpp render/rasterizer.hpp
  render/rasterizer_backward.hpp feedback/feedback_losses.hpp capi/capi_call.hpp
  capi/capi_handles.hpp style/style_json.hpp font/freetype_face.hpp)
set(NOC_INTERNAL_HEADER_PATTERNS "")
foreach(h IN LISTS NOC_INTERNAL_HEADERS)
  if(NOT EXISTS ${NOC_SRC}/${h})
    message(FATAL_ERROR "NOC_INTERNAL_HEADERS names ${h}, which src/noc lacks")
  endif()
  list(APPEND NOC_INTERNAL_HEADER_PATTERNS REGEX "/${h}$" EXCLUDE)
endforeach()
install(DIRECTORY ${NOC_SRC}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/noc
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h" PATTERN "cli" EXCLUDE PATTERN "python" EXCLUDE
  PATTERN "studio" EXCLUDE
  PATTERN "studio" EXCLUDE
  ${NOC_INTERNAL_HEADER_PATTERNS})
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated/noc/export
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/noc)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/noc/version.h
  ${CMAKE_CURRENT_BINARY_DIR}/generated/noc/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/noc)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/noc)
include(cmake/NocComponents.cmake) # each component's dependencies, from its link graph
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/nocConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/nocConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/noc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nocConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nocConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/nocConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/noc)
include(cmake/NocPkgConfig.cmake)

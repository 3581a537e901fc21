find_package(Catch2 REQUIRED)
include(Catch)
# Debian's python3 with fontTools (crafted fonts for the hardening and font-format tests).
find_program(NOC_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)

# The unit tests mirror src/noc/<stage>/: tests/<stage>/test_*.cpp.
file(GLOB NOC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
list(SORT NOC_TEST_SOURCES)
if(NOT NOC_WITH_STUDIO)
  list(FILTER NOC_TEST_SOURCES EXCLUDE REGEX "/studio/test_[^/]*$")
endif()
add_executable(noc_tests support/test_main.cpp support/assertions.cpp ${NOC_TEST_SOURCES})
# HarfBuzz: the kerning and BMFont tests' independent reference; noc_capi: the C API's frames
# against the C++ renderer's (tests/capi/test_capi_frames.cpp).
target_link_libraries(noc_tests PRIVATE noc_test_support noc_cli noc_capi Catch2::Catch2
  ZLIB::ZLIB PkgConfig::NOC_HARFBUZZ)

target_compile_options(noc_tests PRIVATE ${NOC_WARNINGS})
# The example style files (tests/style/test_style_examples.cpp renders them).
target_compile_definitions(noc_tests PRIVATE
  NOC_EXAMPLE_STYLE_DIR="${PROJECT_SOURCE_DIR}/examples/styles")
# Catch2 v2 is one large header, and most test files include the OpenCL C++ bindings (through
# runtime/opencl.hpp, their one configuration): parse both once for the test files (not for the
# file that compiles its main, which must see CATCH_CONFIG_MAIN before the header).
target_precompile_headers(noc_tests PRIVATE <catch2/catch.hpp>
  ${PROJECT_SOURCE_DIR}/src/noc/runtime/opencl.hpp)
set_source_files_properties(support/test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# The tests' own code (assertions, references over small inputs) at -O1: it compiles in far
# less time, and the library under test keeps the build type's optimisation.
target_compile_options(noc_tests PRIVATE $<$<CONFIG:Release>:-O1>)

# PoCL's kernel cache inside the build tree, so CI builds each kernel once per run.
set(NOC_TEST_ENV "POCL_CACHE_DIR=${NOC_POCL_CACHE}")
catch_discover_tests(noc_tests PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}")

# The stages stack: no include points from a lower stage to a higher one (and the check itself
# fails on a tree with a reversed include).
add_test(NAME layers.include_order COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/src/noc
         -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layers.reversed_include_fails COMMAND ${CMAKE_COMMAND}
         -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/support/reversed_layers/noc
         -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
# Nor does a top layer (cli, capi, python) include another.
add_test(NAME layers.top_layer_include_fails COMMAND ${CMAKE_COMMAND}
         -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/support/crossed_top_layers/noc
         -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layers.reversed_include_fails layers.top_layer_include_fails PROPERTIES
  WILL_FAIL TRUE)

# Every kernel launch in src/ takes its work-group from the launch table (LaunchParams) or says
# why not (tools/check-launches); the check fails on a tree with a bare work-group size.
if(NOC_SYSTEM_PYTHON)
  add_test(NAME launches.from_table COMMAND ${NOC_SYSTEM_PYTHON}
           ${PROJECT_SOURCE_DIR}/tools/check-launches ${PROJECT_SOURCE_DIR}/src)
  add_test(NAME launches.bare_size_fails COMMAND ${NOC_SYSTEM_PYTHON}
           ${PROJECT_SOURCE_DIR}/tools/check-launches
           ${CMAKE_CURRENT_SOURCE_DIR}/support/bad_launches)
  set_tests_properties(launches.bare_size_fails PROPERTIES WILL_FAIL TRUE)
  # Every kernel takes at most 12 arguments; a 13-argument kernel fails the check.
  add_test(NAME kernel_args.at_most_12 COMMAND ${NOC_SYSTEM_PYTHON}
           ${PROJECT_SOURCE_DIR}/tools/check-kernel-args ${PROJECT_SOURCE_DIR}/kernels)
  add_test(NAME kernel_args.thirteen_fails COMMAND ${NOC_SYSTEM_PYTHON}
           ${PROJECT_SOURCE_DIR}/tools/check-kernel-args
           ${CMAKE_CURRENT_SOURCE_DIR}/support/bad_kernels)
  set_tests_properties(kernel_args.thirteen_fails PROPERTIES WILL_FAIL TRUE)
endif()

# The CLI: bad input gives one clear message and a non-zero exit.
set(CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
add_test(NAME cli.missing_font COMMAND noc sdf ${CMAKE_CURRENT_BINARY_DIR}/no-such-font.ttf
         --chars A --out ${CLI_OUT})
set_tests_properties(cli.missing_font PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.missing_font_message COMMAND noc sdf ${CMAKE_CURRENT_BINARY_DIR}/no-such-font.ttf
         --chars A --out ${CLI_OUT})
set_tests_properties(cli.missing_font_message PROPERTIES
  PASS_REGULAR_EXPRESSION "file not found.*no-such-font.ttf")
add_test(NAME cli.missing_glyph COMMAND noc sdf ${NOC_FONT_DIR}/Arimo-Regular.ttf
         --chars "Aぁ" --out ${CLI_OUT})
set_tests_properties(cli.missing_glyph PROPERTIES PASS_REGULAR_EXPRESSION "no glyph for U\\+3041")
# Style graphs: --spread/--margin bakes, the example styles, bad style files (tests/cli/cli_style.cmake).
add_test(NAME cli.style COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/CarterOne-Regular.ttf -DPYTHON=${NOC_SYSTEM_PYTHON}
  -DSTYLES=${PROJECT_SOURCE_DIR}/examples/styles -DBAD=${CMAKE_CURRENT_SOURCE_DIR}/support/styles
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-style -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_style.cmake)
set_tests_properties(cli.style PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}")
# Type 1 and WOFF fonts (HarfBuzz shaping through FreeType).
add_test(NAME cli.freetype_fonts COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_TYPE1_TEST_FONT} -DPYTHON=${NOC_SYSTEM_PYTHON}
  -DTTF=${NOC_FONT_DIR}/Arimo-Regular.ttf -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-freetype-fonts
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_freetype_fonts.cmake)
set_tests_properties(cli.freetype_fonts PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}")
add_test(NAME cli.sdf_writes_files COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/CarterOne-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-sdf -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_sdf_files.cmake)
# A damaged PoCL kernel cache is bypassed with one warning naming it (tests/cli/cli_pocl_cache.cmake).
add_test(NAME cli.pocl_cache_damaged COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-pocl-cache -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_pocl_cache.cmake)
add_test(NAME cli.bake_info_infer COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/DancingScript-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-bake -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_bake.cmake)
add_test(NAME cli.eval_files COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/EBGaramond-Regular.ttf
  -DFONT2=${NOC_FONT_DIR}/Arimo-Regular.ttf -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-eval
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_eval.cmake)
add_test(NAME cli.edit COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DMAKE_TARGET=$<TARGET_FILE:make_edit_target>
  -DPSNR=$<TARGET_FILE:image_psnr> -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-edit -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_edit.cmake)
add_test(NAME cli.pages COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-pages -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_pages.cmake)
set_tests_properties(cli.pages PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}" TIMEOUT 900)
add_test(NAME cli.edit_scene COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-edit-scene -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_edit_scene.cmake)
add_test(NAME cli.refine COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/EBGaramond-Regular.ttf
  -DFONT2=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-refine -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_refine.cmake)
set_tests_properties(cli.missing_font cli.missing_font_message cli.missing_glyph cli.sdf_writes_files
  cli.bake_info_infer cli.eval_files cli.edit cli.edit_scene cli.refine
  PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}")

# noc eval with the baselines: a bad method is refused before any work, and a tiny run of both
# baselines without packs prints their column groups.
add_test(NAME cli.eval_bad_method COMMAND noc eval --fonts ${NOC_FONT_DIR}/Arimo-Regular.ttf
         --method noc,nerfs -o ${CMAKE_CURRENT_BINARY_DIR}/cli-eval-methods)
set_tests_properties(cli.eval_bad_method PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown method 'nerfs' \\(known: noc, nerf, gauss\\)")
add_test(NAME cli.eval_baselines COMMAND noc eval --fonts ${NOC_FONT_DIR}/Arimo-Regular.ttf
         --chars o --method nerf,gauss --iterations 20 --batch 256 --gauss-iterations 20
         --gauss-count 200 --gauss-train-size 64 -o ${CMAKE_CURRENT_BINARY_DIR}/cli-eval-methods)
set_tests_properties(cli.eval_baselines PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}"
  PASS_REGULAR_EXPRESSION "NeRF-MLP PSNR \\(vector\\).*2D GS PSNR \\(vector\\).*exact SDF PSNR")

# The CLI's contract: one-line errors with their exit codes, listings, kernel build failures.
add_test(NAME cli.contract COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-contract -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_contract.cmake)
set_tests_properties(cli.contract PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}")

# The C API from a C99 program (tests/capi/): bakes, infers and renders, and checks the statuses
# and messages of bad input.
add_executable(capi_test capi/test_capi.c)
set_target_properties(capi_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_test PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion)
target_link_libraries(capi_test PRIVATE noc_capi m)
set(CAPI_OUT ${CMAKE_CURRENT_BINARY_DIR}/capi-out)
file(MAKE_DIRECTORY ${CAPI_OUT})
add_test(NAME capi.c_program COMMAND capi_test ${NOC_FONT_DIR}/Arimo-Regular.ttf ${CAPI_OUT})
set_tests_properties(capi.c_program PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}"
  FIXTURES_SETUP capi_frames)
# Its frames (coloured text, RGBA8 and GRAY8) against noc render of its pack, pixel for pixel.
add_test(NAME capi.renders_match_cli COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DPYTHON=${NOC_SYSTEM_PYTHON} -DFRAMES=${CAPI_OUT}
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/capi-renders -P ${CMAKE_CURRENT_SOURCE_DIR}/capi/capi_renders.cmake)
set_tests_properties(capi.renders_match_cli PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}"
  FIXTURES_REQUIRED capi_frames)

# The Python module (tests/python/), against the files `noc infer` and `noc sdf` write. Not in
# instrumented builds, which build no module.
if(NOC_BUILD_PYTHON)
  add_test(NAME python.module COMMAND ${NOC_PYTHON_EXECUTABLE}
           ${CMAKE_CURRENT_SOURCE_DIR}/python/test_noc.py)
  set_tests_properties(python.module PROPERTIES ENVIRONMENT
    "${NOC_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python;NOC_EXE=$<TARGET_FILE:noc>;NOC_FONT_DIR=${NOC_FONT_DIR};NOC_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/python-out")
  # The stubs (noc/_noc.pyi) name what the module has, no more, no less.
  add_test(NAME python.stubs COMMAND ${NOC_PYTHON_EXECUTABLE}
           ${CMAKE_CURRENT_SOURCE_DIR}/python/test_stubs.py)
  set_tests_properties(python.stubs PROPERTIES ENVIRONMENT
    "${NOC_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # pip install of the repository into a fresh venv (reusing this build: only the module target
  # is brought up to date), then the examples run from there, without PYTHONPATH. A static
  # Release build's: the wheel holds the module alone.
  if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT BUILD_SHARED_LIBS)
    add_test(NAME python.venv_install COMMAND ${NOC_PYTHON_EXECUTABLE}
             ${CMAKE_CURRENT_SOURCE_DIR}/python/venv_install.py ${PROJECT_SOURCE_DIR}
             ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python-venv
             ${NOC_FONT_DIR}/Arimo-Regular.ttf)
    set_tests_properties(python.venv_install PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}"
      TIMEOUT 600 PASS_REGULAR_EXPRESSION "installed into .* and ran from")
  endif()
endif()

# The installed package: `cmake --install` into a temporary prefix, then examples/ built
# against it with find_package(noc) and run (bakes a word and renders it to a PNG).
add_test(NAME package.consumer_example COMMAND ${CMAKE_COMMAND}
  -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package -DFONT=${NOC_FONT_DIR}/EBGaramond-Regular.ttf
  -DGENERATOR=${CMAKE_GENERATOR} -DCONFIG=$<CONFIG>
  -P ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_example.cmake)
set_tests_properties(package.consumer_example PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}"
  TIMEOUT 900)
# Components, pkg-config, and a shared build run from a moved prefix (tests/package/).
set(NOC_PACKAGE_PYTHON "")
if(NOC_BUILD_PYTHON)
  set(NOC_PACKAGE_PYTHON -DPYTHON=${NOC_PYTHON_EXECUTABLE} -DPYTHON_SITE=${NOC_PYTHON_INSTALL_DIR})
endif()
add_test(NAME package.components COMMAND ${CMAKE_COMMAND}
  -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package-components -DPACK=${CMAKE_CURRENT_BINARY_DIR}/package-test.nocpack
  -DGENERATOR=${CMAKE_GENERATOR} ${NOC_PACKAGE_PYTHON} -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_checks.cmake)
add_test(NAME package.shared COMMAND ${CMAKE_COMMAND}
  -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package-shared -DPACK=${CMAKE_CURRENT_BINARY_DIR}/package-test.nocpack
  -DGENERATOR=${CMAKE_GENERATOR} -DSHARED=ON ${NOC_PACKAGE_PYTHON}
  -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_checks.cmake)
add_test(NAME package.test_pack COMMAND make_test_pack ${NOC_FONT_DIR}/Arimo-Regular.ttf abc 64
  ${CMAKE_CURRENT_BINARY_DIR}/package-test.nocpack)
set_tests_properties(package.test_pack PROPERTIES FIXTURES_SETUP package_pack
  ENVIRONMENT "${NOC_TEST_ENV}")
set_tests_properties(package.components package.shared PROPERTIES FIXTURES_REQUIRED package_pack
  ENVIRONMENT "${NOC_TEST_ENV}" TIMEOUT 1500)

# Hostile input and lost work (the hardening findings), end to end through `noc`: crafted fonts
# (fontTools, tests/support/make_hostile_fonts.py) and packs (make_test_pack).
add_executable(make_test_pack support/make_test_pack.cpp)
target_link_libraries(make_test_pack PRIVATE noc_test_support)
add_executable(make_edit_target support/make_edit_target.cpp)
target_link_libraries(make_edit_target PRIVATE noc_test_support)
add_executable(image_psnr support/image_psnr.cpp)
target_link_libraries(image_psnr PRIVATE noc_test_support)
add_test(NAME cli.hardening COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DMAKE_PACK=$<TARGET_FILE:make_test_pack>
  -DPYTHON=${NOC_SYSTEM_PYTHON} -DMAKE_FONTS=${CMAKE_CURRENT_SOURCE_DIR}/support/make_hostile_fonts.py
  -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-hardening
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_hardening.cmake)
set_tests_properties(cli.hardening PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}" TIMEOUT 900)

# noc atlas end to end (tests/cli/cli_atlas.cmake): metadata checked and the Python reader
# compared with noc render; needs Debian's python3 with NumPy and Pillow.
execute_process(COMMAND ${NOC_SYSTEM_PYTHON} -c "import numpy, PIL" RESULT_VARIABLE NOC_PY_OK
                OUTPUT_QUIET ERROR_QUIET)
if(NOT NOC_SYSTEM_PYTHON OR NOT NOC_PY_OK EQUAL 0)
  message(FATAL_ERROR "the atlas tests need /usr/bin/python3 with NumPy and Pillow "
                      "(Debian: python3-numpy python3-pil; tools/setup.sh installs them)")
endif()
add_executable(text_origin support/text_origin.cpp)
target_link_libraries(text_origin PRIVATE noc_test_support)
add_test(NAME cli.atlas COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DPYTHON=${NOC_SYSTEM_PYTHON}
  -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/atlas/check_atlas.py
  -DREADER=${PROJECT_SOURCE_DIR}/examples/atlas_render.py -DORIGIN=$<TARGET_FILE:text_origin>
  -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-atlas
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_atlas.cmake)
set_tests_properties(cli.atlas PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}" TIMEOUT 900)

# Self-contained packs (the embedded font, the font's hash) and glyph sets (by index, every
# glyph, msdf-atlas-gen charsets, shaping closures with ligatures, skipped characters).
add_test(NAME cli.pack_font COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOTHER=${NOC_FONT_DIR}/CarterOne-Regular.ttf -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-pack-font
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_pack_font.cmake)
add_test(NAME cli.glyph_sets COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DPYTHON=${NOC_SYSTEM_PYTHON} -DFONT_DIR=${NOC_FONT_DIR}
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-glyph-sets
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_glyph_sets.cmake)
set_tests_properties(cli.pack_font cli.glyph_sets PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}")

# Several lines of text in noc render, checked against each line's own render, and noc info
# --json read back by Python.
add_test(NAME cli.text_lines COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DPYTHON=${NOC_SYSTEM_PYTHON}
  -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/cli/check_lines.py -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-text-lines -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_text_lines.cmake)
add_test(NAME cli.info_json COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DPYTHON=${NOC_SYSTEM_PYTHON} -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-info-json -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_info_json.cmake)
add_test(NAME cli.convert COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DPYTHON=${NOC_SYSTEM_PYTHON} -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-convert -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_convert.cmake)
add_test(NAME cli.shards COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/Arimo-Regular.ttf -DPYTHON=${NOC_SYSTEM_PYTHON}
  -DMAKE_FONTS=${CMAKE_CURRENT_SOURCE_DIR}/support/make_font_variants.py
  -DSTOP_BAKE=${CMAKE_CURRENT_SOURCE_DIR}/cli/stop_bake.sh
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-shards -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_shards.cmake)
set_tests_properties(cli.text_lines cli.info_json cli.convert cli.shards PROPERTIES
  ENVIRONMENT "${NOC_TEST_ENV}")
# Outputs shared between processes, planted symlinks and others' files (tests/cli/cli_concurrent.sh).
add_test(NAME cli.concurrent COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_concurrent.sh
  $<TARGET_FILE:noc> ${NOC_FONT_DIR}/Arimo-Regular.ttf ${CMAKE_CURRENT_BINARY_DIR}/cli-concurrent)
set_tests_properties(cli.concurrent PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}" TIMEOUT 900)
# A sharded bake through a single-node Slurm (tools/slurm/): job array + dependent merge, the
# merged pack byte-identical to a one-process bake. Needs slurm-wlm and munge (tools/setup.sh).
# The limit exceeds the script's own bounded steps, so its trap always stops the cluster.
add_test(NAME cli.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_slurm.sh
  $<TARGET_FILE:noc> ${NOC_FONT_DIR}/Arimo-Regular.ttf ${CMAKE_CURRENT_BINARY_DIR}/cli-slurm)
set_tests_properties(cli.slurm PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}" TIMEOUT 1500
  RESOURCE_LOCK slurm)
# The README's command reference is exactly the commands' generated usage lines.
add_test(NAME cli.readme COMMAND ${CMAKE_COMMAND} -DNOC=$<TARGET_FILE:noc>
  -DREADME=${PROJECT_SOURCE_DIR}/README.md -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_readme.cmake)

# GPU instruction sets without a GPU (tools/noc-gpu-isa): every program noc builds, compiled
# offline for one AMD and one NVIDIA target (four programs: all of them take minutes on 2 cores;
# the tool compiles all); fails on a compile error.
add_executable(gpu_programs support/gpu_programs.cpp)
target_link_libraries(gpu_programs PRIVATE noc_test_support)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME gpu.isa COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/noc-gpu-isa
    --build ${CMAKE_BINARY_DIR} --targets gfx1030,nvptx64
    --programs sdf,training-default,bfi-default-pool0,rasterizer-pool0-frame0)
endif()

# noc studio in a real browser (tests/studio/studio_browser.py: headless Chromium through
# Selenium; skipped, exit 77, where neither is installed).
if(NOC_WITH_STUDIO)
  add_test(NAME studio.browser COMMAND ${NOC_SYSTEM_PYTHON}
    ${CMAKE_CURRENT_SOURCE_DIR}/studio/studio_browser.py --noc $<TARGET_FILE:noc>
    --font ${NOC_FONT_DIR}/Arimo-Regular.ttf --out ${CMAKE_CURRENT_BINARY_DIR}/studio-browser)
  set_tests_properties(studio.browser PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}"
    SKIP_RETURN_CODE 77 TIMEOUT 600)
  # Its files are checked before it serves: an output that is an input is one error line.
  add_test(NAME studio.output_is_input COMMAND noc studio
    ${CMAKE_CURRENT_BINARY_DIR}/package-test.nocpack --font ${NOC_FONT_DIR}/Arimo-Regular.ttf
    -o ${CMAKE_CURRENT_BINARY_DIR}/package-test.nocpack)
  set_tests_properties(studio.output_is_input PROPERTIES FIXTURES_REQUIRED package_pack
    PASS_REGULAR_EXPRESSION "noc studio: error \\(I/O error\\): -o .* is also an input")
endif()

find_package(Catch2 REQUIRED)
include(Catch)

add_executable(noc_tests
  test_main.cpp
  test_helpers.cpp
  test_runtime.cpp
  test_segment_math.cpp
  test_font_loader.cpp
  test_sdf_shapes.cpp
  test_sdf_kernel_fonts.cpp
  test_freetype_sign.cpp
  test_render_path.cpp
  test_coverage_reference.cpp
  test_image_io.cpp
  test_char_set.cpp
  test_nocpack.cpp
  test_model_layout.cpp
  test_model_kernels.cpp
  test_trainer.cpp
  test_metrics.cpp
  test_bfi.cpp
  test_rasterizer.cpp
  test_text_layout.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/char_set.cpp)
target_include_directories(noc_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(noc_tests PRIVATE noc_core noc_font noc_pack noc_text noc_image Catch2::Catch2)
target_compile_definitions(noc_tests PRIVATE
  NOC_FONT_DIR="${NOC_FONT_DIR}" NOC_CFF_TEST_FONT="${NOC_CFF_TEST_FONT}")
target_compile_options(noc_tests PRIVATE ${NOC_WARNINGS})

# PoCL's kernel cache inside the build tree, so CI builds each kernel once per run.
set(NOC_TEST_ENV "POCL_CACHE_DIR=${NOC_POCL_CACHE}")
catch_discover_tests(noc_tests PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}")

# The CLI: bad input gives one clear message and a non-zero exit.
add_test(NAME cli.missing_font COMMAND noc sdf ${CMAKE_CURRENT_BINARY_DIR}/no-such-font.ttf
         --chars A --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
set_tests_properties(cli.missing_font PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.missing_font_message COMMAND noc sdf ${CMAKE_CURRENT_BINARY_DIR}/no-such-font.ttf
         --chars A --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
set_tests_properties(cli.missing_font_message PROPERTIES
  PASS_REGULAR_EXPRESSION "file not found.*no-such-font.ttf")
add_test(NAME cli.missing_glyph COMMAND noc sdf ${NOC_FONT_DIR}/Arimo-Regular.ttf
         --chars "Aぁ" --out ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
set_tests_properties(cli.missing_glyph PROPERTIES PASS_REGULAR_EXPRESSION "no glyph for U\\+3041")
add_test(NAME cli.sdf_writes_files COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/CarterOne-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-sdf -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_sdf_files.cmake)
add_test(NAME cli.bake_info_infer COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/DancingScript-Regular.ttf
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-bake -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bake.cmake)
add_test(NAME cli.eval_files COMMAND ${CMAKE_COMMAND}
  -DNOC=$<TARGET_FILE:noc> -DFONT=${NOC_FONT_DIR}/EBGaramond-Regular.ttf
  -DFONT2=${NOC_FONT_DIR}/Arimo-Regular.ttf -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-eval -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_eval.cmake)
set_tests_properties(cli.missing_font cli.missing_font_message cli.missing_glyph cli.sdf_writes_files
  cli.bake_info_infer cli.eval_files
  PROPERTIES ENVIRONMENT "${NOC_TEST_ENV}")

# Fixtures and workload descriptions shared by the tests and the benchmarks, with the tests'
# own kernels (never part of the library's programs).
file(GLOB_RECURSE NOC_TEST_KERNELS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.cl)
noc_embed_kernels(NOC_TEST_EMBEDDED FUNCTION noc::test::test_kernel_sources
  ROOT ${PROJECT_SOURCE_DIR}/tests SOURCES ${NOC_TEST_KERNELS})
add_library(noc_test_support STATIC
  test_helpers.cpp
  random_model.cpp
  workloads.cpp
  ${NOC_TEST_EMBEDDED})
target_include_directories(noc_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(noc_test_support PUBLIC noc_api)
target_compile_definitions(noc_test_support PUBLIC NOC_FONT_DIR="${NOC_FONT_DIR}"
  NOC_CFF_TEST_FONT="${NOC_CFF_TEST_FONT}" NOC_TYPE1_TEST_FONT="${NOC_TYPE1_TEST_FONT}")
target_compile_options(noc_test_support PRIVATE ${NOC_WARNINGS})


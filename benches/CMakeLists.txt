# Benchmarks print tables (device, sizes, medians, ratios against baselines and the device's
# measured limits); they are not tests. Workloads come from tests/support/workloads.hpp, shared
# with the tests of the same kernels.
file(GLOB NOC_BENCH_KERNELS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cl)
noc_embed_kernels(NOC_BENCH_EMBEDDED FUNCTION noc::bench::bench_kernel_sources
  ROOT ${CMAKE_CURRENT_SOURCE_DIR}/kernels SOURCES ${NOC_BENCH_KERNELS})
add_library(noc_bench_util STATIC bench_util.cpp ${NOC_BENCH_EMBEDDED})
target_link_libraries(noc_bench_util PUBLIC noc_test_support)
foreach(bench bench_sdf bench_train bench_bfi bench_render bench_preprocess bench_feedback
  bench_bake)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE noc_bench_util)
  target_compile_options(${bench} PRIVATE ${NOC_WARNINGS})
endforeach()
# Atlas corners: SDF against MSDF atlases (docs/measurements.md, "Atlas types").
add_executable(bench_atlas_corners bench_atlas_corners.cpp)
target_link_libraries(bench_atlas_corners PRIVATE noc_bench_util noc_atlas)
target_compile_options(bench_atlas_corners PRIVATE ${NOC_WARNINGS})
# noc studio's live render (where noc has the studio).
if(NOC_WITH_STUDIO)
  add_executable(bench_studio bench_studio.cpp)
  target_link_libraries(bench_studio PRIVATE noc_bench_util noc_studio)
  target_compile_options(bench_studio PRIVATE ${NOC_WARNINGS})
endif()
# The example styles bench_render draws.
target_compile_definitions(bench_render PRIVATE NOC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# Benchmarks print tables (device, sizes, medians, ratios); they are not tests.
add_library(noc_bench_util STATIC bench_util.cpp)
target_link_libraries(noc_bench_util PUBLIC noc_core noc_font)
target_compile_definitions(noc_bench_util PRIVATE NOC_FONT_DIR="${NOC_FONT_DIR}")
foreach(bench bench_sdf bench_train bench_bfi bench_render)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE noc_bench_util)
  target_compile_options(${bench} PRIVATE ${NOC_WARNINGS})
endforeach()

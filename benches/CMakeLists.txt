add_executable(bench_sdf bench_sdf.cpp bench_util.cpp)
target_link_libraries(bench_sdf PRIVATE noc_core noc_font)
target_compile_definitions(bench_sdf PRIVATE NOC_FONT_DIR="${NOC_FONT_DIR}")
target_compile_options(bench_sdf PRIVATE ${NOC_WARNINGS})

add_executable(bench_train bench_train.cpp bench_util.cpp)
target_link_libraries(bench_train PRIVATE noc_core noc_font)
target_compile_definitions(bench_train PRIVATE NOC_FONT_DIR="${NOC_FONT_DIR}")
target_compile_options(bench_train PRIVATE ${NOC_WARNINGS})

add_executable(bench_bfi bench_bfi.cpp bench_util.cpp)
target_link_libraries(bench_bfi PRIVATE noc_core noc_font)
target_compile_definitions(bench_bfi PRIVATE NOC_FONT_DIR="${NOC_FONT_DIR}")
target_compile_options(bench_bfi PRIVATE ${NOC_WARNINGS})

add_executable(bench_render bench_render.cpp bench_util.cpp)
target_link_libraries(bench_render PRIVATE noc_core noc_font)
target_compile_definitions(bench_render PRIVATE NOC_FONT_DIR="${NOC_FONT_DIR}")
target_compile_options(bench_render PRIVATE ${NOC_WARNINGS})

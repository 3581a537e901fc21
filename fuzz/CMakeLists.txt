# libFuzzer targets (clang): cmake -DCMAKE_CXX_COMPILER=clang++ -DNOC_BUILD_FUZZERS=ON, then
# tools/noc-fuzz [SECONDS] runs each with its seed corpus in fuzz/corpus/<target>/.
foreach(target nocpack font char_set style)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_nocpack PRIVATE noc_pack ZLIB::ZLIB)
target_link_libraries(fuzz_font PRIVATE noc_font)
target_link_libraries(fuzz_char_set PRIVATE noc_base)
target_link_libraries(fuzz_style PRIVATE noc_api)

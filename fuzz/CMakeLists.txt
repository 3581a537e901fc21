# Fuzz targets (clang with libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++-14 -DNOC_BUILD_FUZZERS=ON
add_executable(fuzz_nocpack fuzz_nocpack.cpp)
target_link_libraries(fuzz_nocpack PRIVATE noc_pack ZLIB::ZLIB)
target_compile_options(fuzz_nocpack PRIVATE -fsanitize=fuzzer,address)
target_link_options(fuzz_nocpack PRIVATE -fsanitize=fuzzer,address)

# A program that uses noc as an installed package: bakes a word from a font and renders it.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<noc's install prefix> && cmake --build build
#   build/bake_and_render FONT.ttf out.png
cmake_minimum_required(VERSION 3.20)
project(bake_and_render LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(noc REQUIRED)
add_executable(bake_and_render main.cpp)
target_link_libraries(bake_and_render PRIVATE noc::noc)

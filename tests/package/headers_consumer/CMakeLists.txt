# A consumer that includes every installed header of noc in one file, after the OpenCL C++
# bindings with settings of its own (not noc's): configured by tests/package/package_checks.cmake.
# It compiles only if no installed header includes the library's OpenCL configuration or a
# header that was not installed, and links only if noc's targets force no CL_HPP_* settings.
cmake_minimum_required(VERSION 3.20)
project(headers_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(noc REQUIRED)
find_package(OpenCL REQUIRED)
get_target_property(NOC_INCLUDE_ROOT noc::base INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB_RECURSE headers RELATIVE "${NOC_INCLUDE_ROOT}" "${NOC_INCLUDE_ROOT}/noc/*.hpp")
list(SORT headers)
set(includes "")
foreach(h IN LISTS headers)
  string(APPEND includes "#include \"${h}\"\n")
endforeach()
configure_file(all_headers.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/all_headers.hpp @ONLY)
add_executable(headers_consumer main.cpp)
target_include_directories(headers_consumer PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(headers_consumer PRIVATE noc::noc noc::atlas OpenCL::OpenCL)

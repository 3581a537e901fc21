# A C program over the installed C API alone: find_package(noc COMPONENTS capi) in a project
# that enables C only (tests/package/package_checks.cmake builds and runs it).
cmake_minimum_required(VERSION 3.20)
project(capi_consumer LANGUAGES C)
find_package(noc REQUIRED COMPONENTS capi)
if(NOT noc_capi_FOUND OR NOT TARGET noc::capi)
  message(FATAL_ERROR "find_package(noc COMPONENTS capi) did not load noc::capi")
endif()
add_executable(capi_consumer main.c)
set_target_properties(capi_consumer PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(capi_consumer PRIVATE noc::capi)

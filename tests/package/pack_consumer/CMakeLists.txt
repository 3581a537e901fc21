# A consumer of the pack component alone: configured by tests/package/package_checks.cmake with
# OpenCL, FreeType, libpng, OpenEXR and pkg-config made unfindable, so the component's config
# must not need them. Its own OIIO_* / HARFBUZZ_* variables must survive find_package(noc).
cmake_minimum_required(VERSION 3.20)
project(pack_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(OIIO_FOUND "mine")
set(HARFBUZZ_FOUND "mine")
set(HARFBUZZ_LIBRARIES "mine")
find_package(noc REQUIRED COMPONENTS pack)
if(NOT noc_pack_FOUND OR NOT noc_base_FOUND OR DEFINED noc_core_FOUND)
  message(FATAL_ERROR "components: pack ${noc_pack_FOUND}, base ${noc_base_FOUND}, core ${noc_core_FOUND}")
endif()
if(TARGET noc::core OR TARGET noc::noc)
  message(FATAL_ERROR "find_package(noc COMPONENTS pack) loaded more than the pack component")
endif()
if(NOC_ALL)
  find_package(noc REQUIRED) # everything, with the dependencies found this time
  if(NOT TARGET noc::noc OR NOT noc_noc_FOUND)
    message(FATAL_ERROR "find_package(noc) did not load noc::noc")
  endif()
endif()
if(NOT OIIO_FOUND STREQUAL "mine" OR NOT HARFBUZZ_FOUND STREQUAL "mine" OR
   NOT HARFBUZZ_LIBRARIES STREQUAL "mine")
  message(FATAL_ERROR "find_package(noc) changed the caller's variables")
endif()
add_executable(pack_consumer main.cpp)
target_link_libraries(pack_consumer PRIVATE noc::pack)

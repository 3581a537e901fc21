# One tiny program per component, each in a directory of its own that finds noc with that
# component ALONE (find_package(noc COMPONENTS <c>)), so a component whose config omits a
# dependency its targets link fails to configure or link here. Configured once and built as one
# project by tests/package/package_checks.cmake, which also builds the same sources from each
# noc-<c>.pc alone and runs them all (they really use their component: the text one shapes a word
# with a font, the noc and capi ones render it from a pack).
cmake_minimum_required(VERSION 3.20)
project(components_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_C_STANDARD 99)
set(NOC_COMPONENTS base pack core font text image noc atlas capi)
foreach(NOC_COMPONENT IN LISTS NOC_COMPONENTS)
  add_subdirectory(one one-${NOC_COMPONENT}) # the same source, one binary folder each
endforeach()

# The include-order check: the stage folders of src/noc stack in the order below (the pipeline
# from a font file to a frame, docs/architecture.md), and a file may include "noc/<stage>/..."
# only from its own stage or a lower one. Above them sit the top layers (the command line, the C
# API, the Python module): each may include every stage and itself, and nothing includes a top
# layer. Every folder must be listed; files directly in src/noc (the umbrella header) may include
# any stage but no top layer.
#   cmake -DROOT=<dir holding the stage folders> -P cmake/check_layers.cmake
cmake_minimum_required(VERSION 3.20) # IN_LIST
set(NOC_LAYERS runtime image geometry font sdf model pack inference style render baseline text eval
    feedback pipeline atlas studio)
set(NOC_TOP_LAYERS cli capi python)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=src/noc -P check_layers.cmake")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)
list(LENGTH NOC_LAYERS top_rank)
math(EXPR umbrella_rank "${top_rank} - 1")
file(GLOB_RECURSE files RELATIVE ${ROOT} ${ROOT}/*.hpp ${ROOT}/*.cpp ${ROOT}/*.h)
set(violations "")
set(checked 0)
foreach(f IN LISTS files)
  if(f MATCHES "/")
    string(REGEX REPLACE "/.*$" "" stage "${f}")
    list(FIND NOC_LAYERS ${stage} rank)
    if(stage IN_LIST NOC_TOP_LAYERS)
      set(rank ${top_rank})
    elseif(rank EQUAL -1)
      string(APPEND violations "\n  ${f}: folder '${stage}' is not a stage of NOC_LAYERS")
      continue()
    endif()
  else()
    set(stage "")
    set(rank ${umbrella_rank})
  endif()
  file(STRINGS ${ROOT}/${f} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"noc/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE ".*\"noc/([^/\"]+)/.*" "\\1" target "${line}")
    if(target STREQUAL line)
      continue() # "noc/x.hpp" at the root: the umbrella header, included by no stage
    endif()
    if(target STREQUAL "export")
      continue() # the generated export macros (noc/export/), below every stage, include nothing
    endif()
    list(FIND NOC_LAYERS ${target} trank)
    if(target STREQUAL stage AND target IN_LIST NOC_TOP_LAYERS)
      set(trank ${top_rank}) # a top layer's own headers
    endif()
    if(trank EQUAL -1 OR trank GREATER rank)
      string(STRIP "${line}" line)
      string(APPEND violations "\n  ${f}: ${line} reaches up from '${stage}' to '${target}'")
    endif()
    math(EXPR checked "${checked} + 1")
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR
    "include order violated (stages: ${NOC_LAYERS}; top layers: ${NOC_TOP_LAYERS}):${violations}")
endif()
list(LENGTH files n)
message(STATUS "include order holds: ${n} files, ${checked} includes of noc/<stage>/")

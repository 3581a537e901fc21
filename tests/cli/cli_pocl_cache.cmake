# A damaged PoCL kernel cache (issue 35, finding 10): a truncated kernel .so (SIGBUS in dlopen
# before), a truncated program.bc (a PoCL assertion) and an empty one (no such kernel) each give
# one warning naming the cache folder and the damaged file, and the command, built past the
# cache, succeeds.
#
#   cmake -DNOC=noc -DFONT=fonts/Arimo-Regular.ttf -DOUT=scratch -P cli_pocl_cache.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake) # run_noc, must
file(REMOVE_RECURSE "${OUT}")
set(cache "${OUT}/kcache")
file(MAKE_DIRECTORY "${cache}")
set(ENV{POCL_CACHE_DIR} "${cache}")
unset(ENV{POCL_KERNEL_CACHE})
set(sdf sdf "${FONT}" --chars A --out "${OUT}/sdf")
must(${sdf}) # fills the cache
file(GLOB_RECURSE bitcode "${cache}/*/program.bc")
file(GLOB_RECURSE objects "${cache}/*.so")
if(NOT bitcode OR NOT objects)
  message(FATAL_ERROR "no program.bc or kernel .so in ${cache}: is the device PoCL?")
endif()
list(GET bitcode 0 bc)
list(GET objects 0 so)
file(COPY_FILE "${bc}" "${OUT}/program.bc.good")
file(COPY_FILE "${so}" "${OUT}/kernel.so.good")

# The damaged file, its bytes cut to a length (coreutils' truncate), and its good copy.
foreach(case "so;${so};1000;kernel.so.good" "bc;${bc};100;program.bc.good"
             "empty;${bc};0;program.bc.good")
  list(GET case 0 name)
  list(GET case 1 file)
  list(GET case 2 length)
  list(GET case 3 good)
  execute_process(COMMAND truncate -s ${length} "${file}" RESULT_VARIABLE r)
  if(NOT r EQUAL 0)
    message(FATAL_ERROR "truncate -s ${length} ${file} failed")
  endif()
  run_noc(${sdf})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the command did not get past the damaged cache:\n${log}")
  endif()
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines lines)
  string(FIND "${err}" "PoCL's kernel cache ${cache}" at_folder)
  string(FIND "${err}" "${file}" at_file)
  if(NOT lines EQUAL 1 OR at_folder EQUAL -1 OR at_file EQUAL -1)
    message(FATAL_ERROR "${name}: expected one warning naming ${cache} and ${file}:\n${log}")
  endif()
  # The good bytes back for the next case (the bypassed run left the cache as it was).
  execute_process(COMMAND ${CMAKE_COMMAND} -E copy "${OUT}/${good}" "${file}")
endforeach()
run_noc(${sdf}) # whole again: no warning
if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "the restored cache:\n${log}")
endif()

# noc_embed_kernels(<out-var> FUNCTION <ns::name> ROOT <dir> SOURCES <files...>
#                   [EXTRA <name=path>...])
# Embeds OpenCL C files (named by their path below ROOT) into a generated C++ file whose path is
# stored in <out-var>; the file defines noc::KernelSourceSet <ns::name>().
function(noc_embed_kernels out_var)
  cmake_parse_arguments(ARG "" "FUNCTION;ROOT" "SOURCES;EXTRA" ${ARGN})
  string(REPLACE "::" "_" stem "${ARG_FUNCTION}")
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${stem}.cpp)
  set(entries ${ARG_EXTRA})
  set(deps)
  foreach(e IN LISTS ARG_EXTRA)
    string(REGEX REPLACE "^[^=]*=" "" p "${e}")
    list(APPEND deps ${p})
  endforeach()
  foreach(src IN LISTS ARG_SOURCES)
    file(RELATIVE_PATH name ${ARG_ROOT} ${src})
    list(APPEND entries "${name}=${src}")
    list(APPEND deps ${src})
  endforeach()
  string(REPLACE ";" "|" list "${entries}")
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DFUNCTION=${ARG_FUNCTION} "-DSOURCES=${list}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_kernels.cmake
    DEPENDS ${deps} ${PROJECT_SOURCE_DIR}/cmake/embed_kernels.cmake
    COMMENT "Embedding OpenCL kernels (${ARG_FUNCTION})" VERBATIM)
  set(${out_var} ${out} PARENT_SCOPE)
endfunction()

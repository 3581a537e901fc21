# pkg-config files: noc.pc (the whole library) and noc-<component>.pc, installed beside the
# libraries and relocatable (paths from the file's own place, ${pcfiledir}). Requires and
# Requires.private come from the targets' link graph (cmake/NocComponents.cmake): a static
# build requires publicly everything its library links, so `pkg-config --libs` (with or without
# --static) links it all, in an order the linker can resolve; a shared one requires its public
# dependencies and the private ones privately.
set(NOC_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH pc_to_prefix ${CMAKE_INSTALL_PREFIX}/${NOC_PC_DIR} ${CMAKE_INSTALL_PREFIX})
# Static libraries are C++ and need its runtime, which a C program (over noc-capi) does not link
# by itself: noc-base, below every other component, names it, so it comes after them all.
if(NOT BUILD_SHARED_LIBS)
  set(pc_libs_base " -lstdc++ -lm")
endif()
foreach(c IN LISTS NOC_COMPONENTS)
  if(c STREQUAL "noc")
    set(pc_name noc)
    set(pc_lib noc)
  else()
    set(pc_name noc-${c})
    set(pc_lib noc_${c})
  endif()
  set(pc_requires "")
  set(pc_requires_private "")
  foreach(r IN LISTS NOC_PC_REQUIRES_${c})
    string(APPEND pc_requires " ${r}")
  endforeach()
  foreach(r IN LISTS NOC_PC_REQUIRES_PRIVATE_${c})
    string(APPEND pc_requires_private " ${r}")
  endforeach()
  set(pc_cflags "${pc_cflags_${c}}")
  set(pc_libs "${pc_libs_${c}}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/noc.pc.in
    ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/${pc_name}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/${pc_name}.pc DESTINATION ${NOC_PC_DIR})
endforeach()
